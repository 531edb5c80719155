#pragma once
// StepContext<Dim>: what an effect is told about the step it takes part in.
#include <cstdint>
#include <optional>

#include "acto/core/random.hpp"
#include "acto/object/objects.hpp"
#include "acto/space/segment_grid.hpp"

namespace acto {

namespace detail {
/// The scene's segment grid, built at most once per step and only if some effect asks for it.
template <int Dim>
struct GridCache {
  std::optional<SegmentGrid<Dim>> grid;
  std::uint64_t built_step = ~std::uint64_t(0);
  double reach = 0;  // the largest binding reach of the scene's effects
};
}  // namespace detail

template <int Dim>
class StepContext {
 public:
  StepContext(double dt, std::uint64_t step, double time, std::uint64_t seed, std::uint32_t channel,
              const Objects<Dim>* objects, detail::GridCache<Dim>* grid)
      : dt(dt), step(step), time(time), seed(seed), channel(channel), objects_(objects), grid_(grid) {}

  double dt;             ///< time step (s)
  std::uint64_t step;    ///< index of this step, from 0
  double time;           ///< simulated time at the start of this step (s)
  std::uint64_t seed;    ///< the scene's seed
  std::uint32_t channel; ///< random channel of the effect being called

  /// The effect's own random stream for this step; `index` separates independent users
  /// (e.g. one stream per couple), so draws do not depend on visiting order.
  RandomStream random(std::uint32_t index = 0) const { return RandomStream(seed, step, channel, index); }
  /// The stream of the effect's random force of the compensated noise (add_thermal_force), on
  /// its own channel: drawing it leaves random(index) as it was.
  RandomStream thermal_random(std::uint32_t index = 0) const {
    return RandomStream(seed, step, channel | channel::thermal_force, index);
  }

  /// The segment grid over the scene's fibers at the current positions, for queries within the
  /// scene's largest binding reach. Built on first use in each step.
  const SegmentGrid<Dim>& segment_grid() const {
    if (!grid_->grid || grid_->built_step != step) {
      if (!grid_->grid) grid_->grid.emplace();
      grid_->grid->rebuild(*objects_, grid_->reach);
      grid_->built_step = step;
    }
    return *grid_->grid;
  }

 private:
  const Objects<Dim>* objects_;
  detail::GridCache<Dim>* grid_;
};

}  // namespace acto
