// The paper scene's factory: the composition it is given, valency dispatched to the scene's type,
// bad parameters refused by name, and the same scene as one built by hand, bit for bit.
#include <catch2/catch.hpp>

#include <cstring>

#include <acto/mechanics.hpp>
#include <acto/scenes/paper.hpp>

namespace unit_paper_scene {

using namespace acto;
using Catch::Matchers::Contains;

namespace {
const PaperParameters small{.filaments = 40, .motors = 30, .crosslinkers = 20, .multilinkers = 10, .valency = 3, .box = 1.0, .seed = 9};
}

TEST_CASE("with_paper_scene builds the composition asked for, at its valency", "[unit][scenes]") {
  for (int v = PaperParameters::min_valency; v <= PaperParameters::max_valency; ++v) {
    PaperParameters p = small;
    p.valency = v;
    p.steric = v % 2 == 0;
    const auto seen = with_paper_scene(p, [&](auto& scene) {
      using S = std::decay_t<decltype(scene)>;
      CHECK(paper_valency<S>::value == v);
      CHECK(scene.template effect<Crosslinkers>().size() == 20);
      CHECK(scene.template effect<Motors>().size() == 30);
      const auto& ml = scene.template effect<PaperMultilinkers<S>>();
      CHECK(ml.size() == 10);
      CHECK(ml.singles().size() == static_cast<std::size_t>(10 * v));
      CHECK(scene.objects().num_fibers() == 40);
      CHECK(scene.objects().num_solids() == 10);
      return static_cast<int>(S::num_effects);
    });
    CHECK(seen == (p.steric ? 7 : 6));  // Steric is the seventh effect, or absent
  }
}

TEST_CASE("the factory's scene is the hand-built paper scene, bit for bit after steps", "[unit][scenes]") {
  const Box<3> box(1.0);
  PaperScene<3, Steric> hand({.medium = {}, .seed = 9}, Bending{}, Confinement<Box<3>>(box, 100.0), Brownian{},
                             Crosslinkers(20, box, CouplesParameters{.stiffness = 250}, paper_binder(), paper_binder()),
                             Motors(30, box, CouplesParameters{.stiffness = 250}, paper_motor(), paper_motor()), Multilinkers<3>{},
                             Steric{});
  place_fibers(hand.objects(), 40, FiberParameters{}, box, 9);
  hand.effect<Multilinkers<3>>().place(hand.objects(), 10, box, 9);
  auto made = make_paper_scene<3, Steric>(small);
  ImplicitEuler a({.dt = 0.004}), b({.dt = 0.004});
  for (int i = 0; i < 20; ++i) {
    a.step(hand);
    b.step(made);
  }
  const auto& x = hand.objects().positions();
  const auto& y = made.objects().positions();
  REQUIRE(x.size() == y.size());
  CHECK(std::memcmp(x.data(), y.data(), sizeof(double) * static_cast<std::size_t>(x.size())) == 0);
}

TEST_CASE("bad paper parameters are refused by name, value and range", "[unit][scenes]") {
  PaperParameters p = small;
  p.valency = 9;
  CHECK_THROWS_WITH(with_paper_scene(p, [](auto&) { return 0; }), Contains("valency") && Contains("9") && Contains("[2, 7]"));
  p.valency = 1;
  CHECK_THROWS_WITH(with_paper_scene(p, [](auto&) { return 0; }), Contains("valency = 1"));
  p = small;
  p.box = 0;
  CHECK_THROWS_WITH(with_paper_scene(p, [](auto&) { return 0; }), Contains("box"));
  p = small;
  p.filaments = 0;
  CHECK_THROWS_WITH(make_paper_scene<6>(p), Contains("filaments = 0"));
}

}  // namespace unit_paper_scene
