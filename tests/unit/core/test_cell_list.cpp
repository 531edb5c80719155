// CellList: every pair within the width once and none farther, in 2D and 3D, scattered and
// crowded; the order of the pairs, which steric sums its forces in, pinned; ranges of the order
// joined in turn give that order; bad input.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include <acto/core/cell_list.hpp>
#include <acto/core/random.hpp>

namespace unit_cell_list {

using namespace acto;
using Pairs = std::vector<std::pair<std::size_t, std::size_t>>;

// Uniform in a cube of `side` centred on the origin, so that cells of both signs are used.
template <int Dim>
std::vector<Vec<Dim>> random_points(std::size_t n, double side, std::uint64_t seed) {
  RandomStream random(seed, Dim, 0, 0);
  std::vector<Vec<Dim>> x(n);
  for (auto& p : x)
    for (int d = 0; d < Dim; ++d) p[d] = side * (random.uniform() - 0.5);
  return x;
}

template <int Dim>
Pairs visited(const CellList<Dim>& list) {
  Pairs out;
  list.for_each_pair([&](std::size_t i, std::size_t j) { out.emplace_back(i, j); });
  return out;
}

template <int Dim>
Pairs all_pairs_within(const std::vector<Vec<Dim>>& x, double width) {
  Pairs out;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j)
      if ((x[i] - x[j]).squaredNorm() <= width * width) out.emplace_back(i, j);
  return out;
}

// FNV-1a over the visited indices, in their order.
std::uint64_t sequence_hash(const Pairs& pairs) {
  std::uint64_t h = 14695981039346656037ull;
  for (const auto& [i, j] : pairs)
    for (const std::uint64_t v : {std::uint64_t(i), std::uint64_t(j)}) {
      h ^= v;
      h *= 1099511628211ull;
    }
  return h;
}

template <int Dim>
void check_pairs(std::size_t n, double side, double width, std::size_t expected_count, std::uint64_t expected_order) {
  const auto x = random_points<Dim>(n, side, 7);
  CellList<Dim> list;
  list.rebuild(x, width);
  const Pairs found = visited(list);
  INFO("Dim " << Dim << ", " << n << " points in " << side << " um, width " << width);
  CHECK(std::all_of(found.begin(), found.end(), [](const auto& p) { return p.first < p.second; }));
  // The order is the one the list had as steric's NeighbourGrid: steric's forces are summed in
  // it, so a change here changes every trajectory with steric contacts.
  CHECK(found.size() == expected_count);
  CHECK(sequence_hash(found) == expected_order);
  // Searched in ranges of the points' order (steric's parts on threads), joined in turn: the same
  // sequence, for ranges of one point, of 256 and uneven ones, and an empty range.
  for (std::size_t part : {std::size_t(1), std::size_t(256), std::size_t(777)}) {
    Pairs joined;
    for (std::size_t begin = 0; begin < list.size(); begin += part)
      list.for_each_pair_in(begin, begin + part, [&](std::size_t i, std::size_t j) { joined.emplace_back(i, j); });
    list.for_each_pair_in(5, 5, [&](std::size_t i, std::size_t j) { joined.emplace_back(i, j); });
    CHECK(joined == found);
  }
  Pairs sorted = found;
  std::sort(sorted.begin(), sorted.end());
  CHECK(sorted == all_pairs_within(x, width));
}

TEST_CASE("cell list: every pair within the width once, in its fixed order", "[unit][cell_list]") {
  // Scattered (under one point a cell) and crowded (many a cell, and cells sharing buckets).
  check_pairs<3>(2000, 0.3, 0.02, 2344, 0xc0e4138cf67abd67ull);
  check_pairs<3>(3000, 0.3, 0.05, 72799, 0x1a061a185b42fba6ull);
  check_pairs<3>(3000, 0.5, 0.05, 16864, 0x152b8fe84e6f924cull);
  check_pairs<2>(2000, 1.0, 0.02, 2460, 0x06ef39a55424219cull);
  check_pairs<2>(3000, 0.5, 0.05, 130426, 0xb9530c5382587675ull);
}

TEST_CASE("cell list: a pair at exactly the width is in, one an ulp farther is out", "[unit][cell_list]") {
  // Points on the x axis at multiples of 0.25 (exact in binary), across cell borders; then the
  // last one moved out by an ulp.
  std::vector<Vec3> x;
  for (int i = -3; i <= 3; ++i) x.emplace_back(0.25 * i, 0.0, 0.0);
  CellList<3> list;
  list.rebuild(x, 0.25);
  CHECK(visited(list).size() == 6);
  x.back().x() = std::nextafter(x.back().x(), 1.0);
  list.rebuild(x, 0.25);
  CHECK(visited(list).size() == 5);
}

TEST_CASE("cell list: far from the origin, reused after a larger set, nothing or one point", "[unit][cell_list]") {
  CellList<3> list;
  auto x = random_points<3>(1500, 0.2, 3);
  list.rebuild(x, 0.03);
  CHECK(visited(list).size() > 1000);
  // A smaller set in the same list: nothing of the larger one may come back.
  x.resize(400);
  for (auto& p : x) p += Vec3(1e4, -2e4, 3e4);
  list.rebuild(x, 0.03);
  Pairs found = visited(list);
  std::sort(found.begin(), found.end());
  CHECK(!found.empty());
  CHECK(found == all_pairs_within(x, 0.03));
  list.rebuild({}, 0.03);
  CHECK(visited(list).empty());
  list.rebuild({Vec3::Zero()}, 0.03);
  CHECK(visited(list).empty());
  CHECK(list.size() == 1);
  CHECK(list.cell_size() == 0.03);
}

TEST_CASE("cell list: a bad width or point is an error naming it", "[unit][cell_list]") {
  CellList<2> list;
  CHECK_THROWS_WITH(list.rebuild({}, 0.0), Catch::Contains("cell list width (µm) = 0"));
  CHECK_THROWS_WITH(list.rebuild({}, -1.0), Catch::Contains("cell list width (µm) = -1"));
  std::vector<Vec2> x{Vec2(0, 0), Vec2(std::numeric_limits<double>::quiet_NaN(), 0)};
  CHECK_THROWS_WITH(list.rebuild(x, 0.1), Catch::Contains("point 1 is not finite"));
  x[1] = Vec2(0, 1e300);
  CHECK_THROWS_WITH(list.rebuild(x, 0.1), Catch::Contains("point 1 is not finite or more than 4e18 cells"));
}

}  // namespace unit_cell_list
