#pragma once
// acto::error and the parameter checks that raise it.
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace acto {

/// The one exception acto throws: bad input (naming the parameter, its value and the accepted
/// range) or a numerical failure (naming the step and the object or effect at fault).
class error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
template <class T>
std::string to_text(const T& value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}
}  // namespace detail

/// Throws acto::error "<name> = <value> is out of range: expected <range>".
template <class T>
[[noreturn]] void throw_parameter(std::string_view name, const T& value, std::string_view range) {
  throw error(std::string(name) + " = " + detail::to_text(value) + " is out of range: expected " +
              std::string(range));
}

/// Requires a finite value > 0.
inline void require_positive(std::string_view name, double value) {
  if (!(std::isfinite(value) && value > 0)) throw_parameter(name, value, "a finite value > 0");
}
/// Requires a finite value >= 0.
inline void require_non_negative(std::string_view name, double value) {
  if (!(std::isfinite(value) && value >= 0)) throw_parameter(name, value, "a finite value >= 0");
}
/// Requires a finite value (any sign).
inline void require_finite(std::string_view name, double value) {
  if (!std::isfinite(value)) throw_parameter(name, value, "a finite value");
}
/// Requires lo <= value <= hi.
template <class T>
void require_in_range(std::string_view name, T value, T lo, T hi) {
  if (!(value >= lo && value <= hi))
    throw_parameter(name, value, "[" + detail::to_text(lo) + ", " + detail::to_text(hi) + "]");
}

}  // namespace acto
