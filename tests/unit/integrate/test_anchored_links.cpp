// AnchoredLinks (integrate/anchored_links.hpp): the eliminated product's two passes in rigid
// coordinates equal the springs' own full-coordinate product (LinkSpring::add_stiffness) with the
// solids' points moving rigidly, and their bits are the same for 1, 2 and 3 threads.
#include <catch2/catch.hpp>

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <acto/core/parallel.hpp>
#include <acto/core/random.hpp>
#include <acto/integrate/anchored_links.hpp>
#include <acto/model/link_spring.hpp>
#include <acto/model/thermal_force.hpp>
#include <acto/object/objects.hpp>

namespace unit_anchored_links {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;
using O = Objects<3>;
constexpr int R = O::rigid_dofs;

namespace {
struct Fixture {
  O objects;
  std::vector<LinkSpring> links;
  std::vector<std::size_t> solid_points;  // first point of each solid
  Eigen::VectorXd v, w;                   // v on the fibers (zero on the solids), w per solid
};

// `fibers` fibers of 6 points, `solids` three-point solids, and `per_solid` springs from each
// solid's points to random places on random fibers. Interleaved: the springs visit the solids
// twice (two runs per solid), which the threaded load pass must then leave serial.
Fixture make_fixture(std::size_t fibers, std::size_t solids, int per_solid, bool interleaved) {
  Fixture x;
  RandomStream random(11, 0, 0, 0);
  const FiberParameters p{.length = 0.5, .segmentation = 0.1};
  for (std::size_t f = 0; f < fibers; ++f) x.objects.add_fiber(p, Vec3(0.01 * f, 0.3, 0), Vec3(0, 0, 1));
  for (std::size_t s = 0; s < solids; ++s) {
    x.solid_points.push_back(x.objects.num_points());
    const Vec3 c(0.02 * s, 0, 0);
    x.objects.add_solid({c + Vec3(0.01, 0, 0), c + Vec3(0, 0.01, 0), c + Vec3(0, 0, 0.01)}, {0.005, 0, 0});
  }
  for (int pass = 0; pass < (interleaved ? 2 : 1); ++pass)
    for (std::size_t s = 0; s < solids; ++s)
      for (int h = 0; h < (interleaved ? per_solid / 2 : per_solid); ++h) {
        const std::size_t f = random.below(static_cast<std::uint32_t>(fibers));
        const std::size_t first = x.objects.fiber(f).first_point();
        const double at = random.uniform();
        const bool on_vertex = h % 3 == 0;  // weight 0: end b on one point
        x.links.push_back({.a = {x.solid_points[s] + std::size_t(h % 3), 0.0},
                           .b = {first + random.below(5), on_vertex ? 0.0 : at},
                           .stiffness = 100 + 10 * random.uniform()});
      }
  x.v = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(3 * x.objects.num_points()));
  for (std::size_t f = 0; f < fibers; ++f)
    for (std::size_t i = 0; i < 6; ++i)
      x.v.segment<3>(3 * static_cast<Eigen::Index>(x.objects.fiber(f).first_point() + i)) = gaussian_vector<3>(random);
  x.w.resize(static_cast<Eigen::Index>(R * solids));
  for (Eigen::Index i = 0; i < x.w.size(); ++i) x.w[i] = random.gaussian();
  return x;
}

struct Passes {
  Eigen::VectorXd loads, product;
};
Passes run_passes(Fixture& x, std::size_t threads) {
  AnchoredLinks<3> anchored;
  anchored.add(x.objects, x.links);
  Passes out{Eigen::VectorXd::Zero(x.w.size()), Eigen::VectorXd::Zero(x.v.size())};
  with_threads(threads, [&] {
    anchored.take_loads(x.v, out.loads);
    anchored.add_product(x.w, out.product);
  });
  return out;
}

// The reference: Jᵀ of K v on the solids' points, and K u on the fibers' with u = v there and
// the solids' rigid motions J w on their points.
Passes reference(const Fixture& x) {
  Passes ref{Eigen::VectorXd::Zero(x.w.size()), Eigen::VectorXd::Zero(x.v.size())};
  Eigen::VectorXd kv = Eigen::VectorXd::Zero(x.v.size()), u = x.v;
  for (const LinkSpring& l : x.links) l.add_stiffness<3>(x.v, kv);
  for (std::size_t s = 0; s < x.solid_points.size(); ++s)
    for (std::size_t i = 0; i < 3; ++i) {
      const auto e = static_cast<Eigen::Index>(3 * (x.solid_points[s] + i));
      const Vec3 arm = x.objects.solid_arm(s, i), f = kv.segment<3>(e);
      ref.loads.segment<3>(R * static_cast<Eigen::Index>(s)) += f;
      ref.loads.segment<3>(R * static_cast<Eigen::Index>(s) + 3) += O::moment(arm, f);
      const auto ws = x.w.segment<R>(R * static_cast<Eigen::Index>(s));
      u.segment<3>(e) = ws.head<3>() + O::cross(ws.tail<3>(), arm);
    }
  for (const LinkSpring& l : x.links) l.add_stiffness<3>(u, ref.product);
  for (std::size_t p : x.solid_points) ref.product.segment<9>(3 * static_cast<Eigen::Index>(p)).setZero();
  return ref;
}
}  // namespace

TEST_CASE("AnchoredLinks: loads and product equal the springs' full product, any threads", "[integrate][threads]") {
  const bool interleaved = GENERATE(false, true);
  CAPTURE(interleaved);
  // 150 solids: three chunks of the load pass; 100 fibers: four groups of the product's.
  Fixture x = make_fixture(100, 150, 6, interleaved);
  const Passes one = run_passes(x, 1), ref = reference(x);
  // Summed in another order than the reference: equal to rounding of the largest term.
  CHECK((one.loads - ref.loads).lpNorm<Eigen::Infinity>() <= 1e-12 * ref.loads.lpNorm<Eigen::Infinity>());
  CHECK((one.product - ref.product).lpNorm<Eigen::Infinity>() <= 1e-12 * ref.product.lpNorm<Eigen::Infinity>());
  CHECK(ref.product.lpNorm<Eigen::Infinity>() > 0);
  const AllowThreads allow(3);  // three threads even on a machine of two cores
  for (std::size_t threads : {2, 3}) {
    CAPTURE(threads);
    const Passes many = run_passes(x, threads);
    CHECK(many.loads == one.loads);  // bit for bit
    CHECK(many.product == one.product);
  }
}

TEST_CASE("AnchoredLinks: a spring that does not start on a solid is refused", "[integrate]") {
  Fixture x = make_fixture(2, 1, 2, false);
  AnchoredLinks<3> anchored;
  std::vector<LinkSpring> wrong = {x.links[0]};
  wrong[0].rest_length = 0.01;
  CHECK_THROWS_WITH(anchored.add(x.objects, wrong), Catch::Contains("rest length 0"));
  wrong = {x.links[0]};
  std::swap(wrong[0].a, wrong[0].b);
  CHECK_THROWS_WITH(anchored.add(x.objects, wrong), Catch::Contains("must start on a solid's point"));
}

}  // namespace unit_anchored_links
