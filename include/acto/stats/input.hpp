#pragma once
// Input checks shared by the stats/ headers: a sample's size and the finiteness of its values,
// each failure an acto::error naming the parameter, the value and the accepted range.
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "acto/core/error.hpp"

namespace acto::detail {

/// Requires values.size() >= min_size and every value finite; `name` names the input.
inline void require_sample(std::string_view name, std::span<const double> values,
                           std::size_t min_size) {
  if (values.size() < min_size)
    throw_parameter(std::string(name) + " size", values.size(),
                    ">= " + to_text(min_size));
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]))
      throw_parameter(std::string(name) + "[" + to_text(i) + "]", values[i], "a finite value");
}

}  // namespace acto::detail
