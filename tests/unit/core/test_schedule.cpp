// Schedule: "every T seconds" as whole steps, rounded to the nearest, at least one.
#include <catch2/catch.hpp>

#include <acto/core/schedule.hpp>

namespace unit_schedule {

using namespace acto;
using Catch::Matchers::Contains;

TEST_CASE("a schedule is due every round(T / dt) steps, from step 0", "[unit][schedule]") {
  const Schedule every_second(1.0, 0.004);
  CHECK(every_second.every() == 250);
  CHECK(every_second.due(0));
  CHECK_FALSE(every_second.due(249));
  CHECK(every_second.due(250));
  CHECK(every_second.due(500));
  // 0.01 / 0.004 = 2.5 rounds to 3 (llround: half away from zero); below half a step, one step.
  CHECK(Schedule(0.01, 0.004).every() == 3);
  CHECK(Schedule(0.001, 0.004).every() == 1);
  CHECK_FALSE(Schedule().due(0));
  CHECK(steps_in(600, 0.004) == 150000);
  CHECK(steps_in(0.8, 0.2) == 4);  // 3.9999999999999996 rounds to 4
}

TEST_CASE("a schedule refuses a non-positive interval or dt, naming it", "[unit][schedule]") {
  CHECK_THROWS_WITH(Schedule(0, 0.004), Contains("interval") && Contains("0"));
  CHECK_THROWS_WITH(Schedule(1, -1), Contains("dt") && Contains("-1"));
  CHECK_THROWS_WITH(steps_in(-1, 0.004), Contains("duration"));
}

}  // namespace unit_schedule
