#pragma once
// BodyRef: where a body (a fiber or a solid) sits in the scene's flat storage of points.
#include <cstddef>
#include <cstdint>

namespace acto {

/// A body is a fiber or a solid: a contiguous range of points with one mobility–projection.
struct BodyRef {
  enum class Kind : std::uint8_t { fiber, solid } kind;
  std::size_t index;        ///< among the fibers or among the solids
  std::size_t first_point;
  std::size_t num_points;
};

}  // namespace acto
