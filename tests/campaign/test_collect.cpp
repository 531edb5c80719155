// acto_campaign collect against numpy and scipy: the summaries of a fixture's runs (synthetic
// order parameters with undefined values, a shorter run, a group of one done run, a partial run
// without its done marker) equal fixtures/collect/expected/*.csv from make_collect_fixture.py.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "campaign_support.hpp"

namespace collect_test {

using namespace campaign_test;

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1) fields.push_back(line.substr(start, comma - start));
    fields.push_back(line.substr(start));
    rows.push_back(fields);
  }
  return rows;
}

bool is_number(const std::string& s, double& x) {
  char* end = nullptr;
  x = std::strtod(s.c_str(), &end);
  return !s.empty() && end == s.c_str() + s.size();
}

// The same table: equal headers and texts, numbers within `relative` and `absolute` (for values
// near zero: a correlation of independent columns, a band's end near zero).
void check_table(const fs::path& got_path, const fs::path& expected_path, double relative, double absolute = 1e-12) {
  INFO(got_path.filename().string());
  const auto got = csv_rows(read(got_path)), expected = csv_rows(read(expected_path));
  REQUIRE(got.size() == expected.size());
  REQUIRE(got.size() > 1);
  CHECK(got[0] == expected[0]);
  std::size_t numbers = 0;
  for (std::size_t r = 1; r < got.size(); ++r) {
    INFO("row " << r);
    REQUIRE(got[r].size() == expected[r].size());
    for (std::size_t c = 0; c < got[r].size(); ++c) {
      INFO("column " << expected[0][c]);
      double a = 0, b = 0;
      if (is_number(expected[r][c], b) && is_number(got[r][c], a)) {
        CHECK(std::abs(a - b) <= relative * std::abs(b) + absolute);
        ++numbers;
      } else {
        CHECK(got[r][c] == expected[r][c]);  // a text, or empty (undefined) in both
      }
    }
  }
  CHECK(numbers > 10);
}

TEST_CASE("campaign collect: means, sds, 90% bands, state, correlations and PMFs equal numpy/scipy's, on a partial campaign",
          "[campaign]") {
  const auto dir = work_dir("collect");
  const Campaign campaign{dir};
  const fs::path fixture = fs::path(ACTO_FIXTURES) / "collect";
  REQUIRE(campaign("plan " + (fixture / "campaign.json").string() + " --out " + (dir / "C").string()) == 0);
  fs::copy(fixture / "runs", dir / "C" / "runs", fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  REQUIRE(campaign("collect " + (dir / "C").string()) == 0);
  // How many runs each group has of how many planned: run 7's table has no done marker.
  CHECK(campaign.err().find("collect: motors=(default) valency=2: 3 of 3 runs\n") != std::string::npos);
  CHECK(campaign.err().find("collect: motors=5 valency=3: 1 of 3 runs\n") != std::string::npos);
  CHECK(campaign.err().find("collect: 7 of 9 runs done") != std::string::npos);
  check_table(dir / "C/summary/groups.csv", fixture / "expected/groups.csv", 0);
  // The bands to 1e-10 (values of order 0.1 to 10): scipy 1.10's t.ppf is off by up to 2e-11
  // (t.ppf(0.95, 1) = 6.313751514800932, tan(0.45 pi) = 6.313751514675043, Boost's
  // 6.3137515146750376; test_bands.cpp); the means and sds to 1e-12 all the same.
  check_table(dir / "C/summary/timeseries.csv", fixture / "expected/timeseries.csv", 1e-10, 1e-10);
  check_table(dir / "C/summary/state.csv", fixture / "expected/state.csv", 1e-12);
  check_table(dir / "C/summary/correlation.csv", fixture / "expected/correlation.csv", 1e-12);
  check_table(dir / "C/summary/pmf.csv", fixture / "expected/pmf.csv", 1e-10);
  // The summaries themselves hold what the formats promise: with n = 1, sd and band are empty.
  const auto rows = csv_rows(read(dir / "C/summary/timeseries.csv"));
  CHECK(rows[0][5] == "time");
  CHECK(rows.back()[6] == "1");
  CHECK(rows.back()[9].empty());
  // Nothing done: nothing to collect (exit 1), no summary written.
  REQUIRE(campaign("plan " + (fixture / "campaign.json").string() + " --out " + (dir / "E").string()) == 0);
  CHECK(campaign("collect " + (dir / "E").string()) == 1);
  CHECK(campaign.err().find("no run is done yet") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "E/summary"));
}

}  // namespace collect_test
