#pragma once
// Test support for stats/: reads the fixture files written by fixtures/make_stats_fixtures.py
// (blocks "# name rows cols" followed by the numbers) and compares arrays.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "acto/core/random.hpp"

namespace acto::test {

/// The named arrays of one fixture file.
class StatsFixture {
 public:
  explicit StatsFixture(const std::string& file) {
    const std::string path = "fixtures/" + file;
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot open " + path);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      std::istringstream header(line);
      std::string hash, name;
      Eigen::Index rows = 0, cols = 0;
      if (!(header >> hash >> name >> rows >> cols) || hash != "#")
        throw std::runtime_error(path + ": bad block header: " + line);
      Eigen::MatrixXd m(rows, cols);
      for (Eigen::Index i = 0; i < rows; ++i)
        for (Eigen::Index j = 0; j < cols; ++j) {
          std::string token;
          if (!(in >> token)) throw std::runtime_error(path + ": short block " + name);
          m(i, j) = std::strtod(token.c_str(), nullptr);  // reads nan and inf too
        }
      std::getline(in, line);  // rest of the last line
      blocks_[name] = m;
    }
  }
  /// The block as a matrix.
  const Eigen::MatrixXd& matrix(const std::string& name) const {
    const auto it = blocks_.find(name);
    if (it == blocks_.end()) throw std::runtime_error("no fixture block " + name);
    return it->second;
  }
  /// The block's values, row by row.
  std::vector<double> vector(const std::string& name) const {
    const Eigen::MatrixXd& m = matrix(name);
    std::vector<double> v;
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      for (Eigen::Index j = 0; j < m.cols(); ++j) v.push_back(m(i, j));
    return v;
  }
  /// A 1 × 1 block.
  double scalar(const std::string& name) const { return matrix(name)(0, 0); }

 private:
  std::map<std::string, Eigen::MatrixXd> blocks_;
};

/// max_i |got_i − want_i| / max(|want_i|, floor); +inf on a size mismatch or a NaN.
inline double max_relative_error(std::span<const double> got, std::span<const double> want,
                                 double floor = 0.0) {
  if (got.size() != want.size()) return INFINITY;
  double worst = 0.0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    if (got[i] == want[i]) continue;  // also 0 == 0 and inf == inf
    const double e = std::abs(got[i] - want[i]) / std::max(std::abs(want[i]), floor);
    if (std::isnan(e)) return INFINITY;
    worst = std::max(worst, e);
  }
  return worst;
}

/// n standard normal deviates times `scale`, from a seeded acto stream.
inline std::vector<double> normal_sample(std::size_t n, std::uint64_t seed, double scale = 1.0) {
  RandomStream rng(seed, 0, channel::setup, 0);
  std::vector<double> x(n);
  for (double& v : x) v = scale * rng.gaussian();
  return x;
}

}  // namespace acto::test
