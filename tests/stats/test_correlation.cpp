// Pearson correlation matrix against numpy.corrcoef (fixtures/correlation.txt) and exact cases.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "acto/stats/correlation.hpp"
#include "stats_fixture.hpp"

namespace stats_correlation {  // each file its own namespace: a folder's files compile as one unit

using Catch::Matchers::Contains;

namespace {
std::vector<double> flat(const Eigen::MatrixXd& m) {
  std::vector<double> v;
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) v.push_back(m(i, j));
  return v;
}
}  // namespace

TEST_CASE("stats/correlation: matrix equals numpy corrcoef") {
  const acto::test::StatsFixture f("correlation.txt");
  const Eigen::MatrixXd r = acto::correlation_matrix(f.matrix("data"));
  CHECK(acto::test::max_relative_error(flat(r), f.vector("corrcoef")) <= 1e-9);
  CHECK((r - r.transpose()).cwiseAbs().maxCoeff() <= 1e-15);
  for (Eigen::Index i = 0; i < r.rows(); ++i) CHECK(r(i, i) == Approx(1.0).epsilon(1e-15));

  // the overload taking columns gives the same matrix
  const Eigen::MatrixXd& data = f.matrix("data");
  std::vector<std::vector<double>> columns;
  for (Eigen::Index j = 0; j < data.cols(); ++j)
    columns.emplace_back(data.col(j).data(), data.col(j).data() + data.rows());
  CHECK(acto::correlation_matrix(columns) == r);
  // to rounding: a two-column product may take other vector kernels (-march=native: 1 ulp)
  CHECK(acto::pearson_correlation(columns[0], columns[3]) == Approx(r(0, 3)).epsilon(1e-14));
}

TEST_CASE("stats/correlation: a constant column gives NaN as numpy") {
  const acto::test::StatsFixture f("correlation.txt");
  const Eigen::MatrixXd r = acto::correlation_matrix(f.matrix("const_data"));
  const Eigen::MatrixXd& want = f.matrix("const_corrcoef");
  for (Eigen::Index i = 0; i < 3; ++i)
    for (Eigen::Index j = 0; j < 3; ++j) {
      INFO("entry " << i << " " << j);
      if (std::isnan(want(i, j))) {
        CHECK(std::isnan(r(i, j)));
      } else {
        CHECK(std::abs(r(i, j) - want(i, j)) <= 1e-9 * std::abs(want(i, j)));
      }
    }
  CHECK(std::isnan(r(1, 1)));
  CHECK(std::isnan(acto::pearson_correlation(std::vector<double>{1, 2, 3},
                                             std::vector<double>{4, 4, 4})));
}

TEST_CASE("stats/correlation: linear relations give plus and minus one") {
  const std::vector<double> x = acto::test::normal_sample(500, 31);
  std::vector<double> affine, negated;
  for (double v : x) {
    affine.push_back(2 * v + 1);
    negated.push_back(-v);
  }
  CHECK(acto::pearson_correlation(x, affine) == Approx(1.0).epsilon(1e-14));
  CHECK(acto::pearson_correlation(x, negated) == Approx(-1.0).epsilon(1e-14));
  CHECK(std::abs(acto::pearson_correlation(x, affine)) <= 1.0);  // clipped as numpy
  // independent samples: |r| within 4 standard errors (1/sqrt(n)) of 0
  const std::vector<double> y = acto::test::normal_sample(500, 32);
  CHECK(std::abs(acto::pearson_correlation(x, y)) < 4 / std::sqrt(500.0));
}

TEST_CASE("stats/correlation: bad input throws naming the parameter") {
  REQUIRE_THROWS_AS(acto::correlation_matrix(Eigen::MatrixXd(1, 3)), acto::error);
  REQUIRE_THROWS_WITH(acto::correlation_matrix(Eigen::MatrixXd::Zero(1, 3)),
                      Contains("observations (rows) = 1") && Contains(">= 2"));
  REQUIRE_THROWS_WITH(acto::correlation_matrix(Eigen::MatrixXd(4, 0)),
                      Contains("variables (columns) = 0"));
  Eigen::MatrixXd bad = Eigen::MatrixXd::Ones(3, 2);
  bad(2, 1) = NAN;
  REQUIRE_THROWS_WITH(acto::correlation_matrix(bad), Contains("data(2, 1) = nan"));
  const std::vector<std::vector<double>> ragged{{1, 2, 3}, {1, 2}};
  REQUIRE_THROWS_WITH(acto::correlation_matrix(ragged),
                      Contains("columns[1] size = 2") && Contains("3"));
  REQUIRE_THROWS_WITH(acto::pearson_correlation(std::vector<double>{1, 2, 3},
                                                std::vector<double>{1, 2}),
                      Contains("y size = 2") && Contains("size of x, 3"));
}

}  // namespace stats_correlation
