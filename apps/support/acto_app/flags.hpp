#pragma once
// Typed flags for acto's programs. Each add_* registers a flag on a CLI::App, bound to a
// variable whose current value is the default; the flag checks its own value when parsed and,
// when it refuses one, names itself: "--box = -1 is out of range: expected a finite value > 0"
// (acto::app::run prints it, exit 2). Each flag's help line ends with "[default: ...]".
// Numbers are read with std::from_chars (correctly rounded: the same double std::stod gives, so a
// value means bit for bit what it meant before), a leading '+' accepted ("+0.5"); hexadecimal,
// "inf", "nan" and trailing characters are refused. CLI11's own conversion is not used: it goes
// through long double (rounding twice) and takes "010" as octal and "-1" as a huge unsigned.
#include <CLI/CLI.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "acto/integrate/integrator_parameters.hpp"
#include "acto/integrate/noise_scheme.hpp"
#include "acto/integrate/solid_motion.hpp"

namespace acto::app {

namespace detail {

[[noreturn]] inline void refuse(std::string_view flag, std::string_view text, std::string_view problem,
                                std::string_view expected) {
  throw CLI::ValidationError(std::string(flag) + " = " + std::string(text) + " " + std::string(problem) + ": expected " +
                             std::string(expected));
}

// "+0.5" -> "0.5"; a '+' not followed by a digit or '.' stays, and from_chars refuses it.
inline std::string_view without_plus(std::string_view s) {
  if (s.size() > 1 && s[0] == '+' && (s[1] == '.' || (s[1] >= '0' && s[1] <= '9'))) s.remove_prefix(1);
  return s;
}

template <class T>
bool read_whole(std::string_view s, T& x) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

inline std::string shortest(double x) {
  std::array<char, 32> buf{};
  const auto end = std::to_chars(buf.data(), buf.data() + buf.size(), x).ptr;
  return std::string(buf.data(), end);
}

inline std::string with_default(const std::string& what, const std::string& value) {
  return value.empty() ? what : what + " [default: " + value + "]";
}

}  // namespace detail

/// `text` as a finite real; CLI::ValidationError naming `flag` and `expected` otherwise.
inline double parse_real(std::string_view flag, std::string_view text, std::string_view expected = "a finite number") {
  double x = 0;
  if (!detail::read_whole(detail::without_plus(text), x)) detail::refuse(flag, text, "is not a number", expected);
  if (!std::isfinite(x)) detail::refuse(flag, text, "is not finite", expected);
  return x;
}

/// `text` as an integer in [lo, hi]: digits with an optional sign, or a real without a fraction
/// ("1e3"); CLI::ValidationError naming `flag` otherwise.
template <std::integral T>
T parse_count(std::string_view flag, std::string_view text, T lo, T hi) {
  const std::string expected = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  const std::string_view s = detail::without_plus(text);
  std::int64_t i = 0;
  std::uint64_t u = 0;
  double x = 0;
  bool large = false;  // u holds a value above INT64_MAX
  if (detail::read_whole(s, i)) {
  } else if (detail::read_whole(s, u)) {
    large = true;
  } else if (detail::read_whole(s, x) && std::isfinite(x) && x == std::floor(x)) {
    if (std::fabs(x) > 0x1p53) detail::refuse(flag, text, "is out of range", expected);  // not exact as a double
    i = static_cast<std::int64_t>(x);
  } else {
    detail::refuse(flag, text, "is not an integer", expected);
  }
  const bool inside = large ? std::cmp_less_equal(lo, u) && std::cmp_less_equal(u, hi)
                            : std::cmp_less_equal(lo, i) && std::cmp_less_equal(i, hi);
  if (!inside) detail::refuse(flag, text, "is out of range", expected);
  return large ? static_cast<T>(u) : static_cast<T>(i);
}

/// A count: an integer flag in [lo, hi] (e.g. --filaments, --seed).
template <std::integral T>
CLI::Option* add_count(CLI::App& app, const std::string& flag, T& target, const std::string& what, T lo, T hi) {
  return app
      .add_option_function<std::string>(
          flag, [&target, flag, lo, hi](const std::string& text) { target = parse_count(flag, text, lo, hi); },
          detail::with_default(what, std::to_string(target)))
      ->type_name("INT");
}

/// A real flag in [lo, hi].
inline CLI::Option* add_real(CLI::App& app, const std::string& flag, double& target, const std::string& what, double lo,
                             double hi) {
  const std::string expected = "a value in [" + detail::shortest(lo) + ", " + detail::shortest(hi) + "]";
  return app
      .add_option_function<std::string>(
          flag,
          [&target, flag, lo, hi, expected](const std::string& text) {
            const double x = parse_real(flag, text, expected);
            if (!(x >= lo && x <= hi)) detail::refuse(flag, text, "is out of range", expected);
            target = x;
          },
          detail::with_default(what, detail::shortest(target)))
      ->type_name("REAL");
}

/// A finite real flag > 0 (and at most `max`): a time, a length, an interval.
inline CLI::Option* add_positive(CLI::App& app, const std::string& flag, double& target, const std::string& what,
                                 double max = std::numeric_limits<double>::max()) {
  const std::string expected =
      max == std::numeric_limits<double>::max() ? "a finite value > 0" : "a value in (0, " + detail::shortest(max) + "]";
  return app
      .add_option_function<std::string>(
          flag,
          [&target, flag, max, expected](const std::string& text) {
            const double x = parse_real(flag, text, expected);
            if (!(x > 0 && x <= max)) detail::refuse(flag, text, "is out of range", expected);
            target = x;
          },
          detail::with_default(what, detail::shortest(target)))
      ->type_name("REAL");
}

/// A flag taking one of `choices` (name, value), e.g. --solver bicgstab|cg.
template <class T>
CLI::Option* add_choice(CLI::App& app, const std::string& flag, T& target, const std::string& what,
                        std::vector<std::pair<std::string, T>> choices) {
  std::string names, expected, current;
  for (std::size_t c = 0; c < choices.size(); ++c) {
    names += (c ? "|" : "") + choices[c].first;
    expected += (c == 0 ? "" : c + 1 == choices.size() ? " or " : ", ") + choices[c].first;
    if (current.empty() && choices[c].second == target) current = choices[c].first;
  }
  return app
      .add_option_function<std::string>(
          flag,
          [&target, flag, choices, expected](const std::string& text) {
            for (const auto& [name, value] : choices)
              if (name == text) {
                target = value;
                return;
              }
            throw CLI::ValidationError(flag + " = " + text + ": expected " + expected);
          },
          detail::with_default(what, current))
      ->type_name(names);
}

/// An on|off flag (e.g. --steric on).
inline CLI::Option* add_switch(CLI::App& app, const std::string& flag, bool& target, const std::string& what) {
  return add_choice(app, flag, target, what, {{"on", true}, {"off", false}});
}

/// A comma-separated list of reals, each in [lo, hi] (e.g. --graphml-at 10,20.5); given, it
/// replaces the default list.
inline CLI::Option* add_reals(CLI::App& app, const std::string& flag, std::vector<double>& target, const std::string& what,
                              double lo = std::numeric_limits<double>::lowest(),
                              double hi = std::numeric_limits<double>::max()) {
  constexpr double lowest = std::numeric_limits<double>::lowest(), highest = std::numeric_limits<double>::max();
  const std::string expected = lo == lowest && hi == highest ? "comma-separated numbers"
                               : hi == highest ? "comma-separated numbers >= " + detail::shortest(lo)
                               : lo == lowest  ? "comma-separated numbers <= " + detail::shortest(hi)
                                               : "comma-separated numbers in [" + detail::shortest(lo) + ", " + detail::shortest(hi) + "]";
  std::string current;
  for (std::size_t i = 0; i < target.size(); ++i) current += (i ? "," : "") + detail::shortest(target[i]);
  return app
      .add_option_function<std::string>(
          flag,
          [&target, flag, lo, hi, expected](const std::string& text) {
            std::vector<double> list;
            for (std::size_t start = 0;;) {
              const std::size_t comma = text.find(',', start);
              const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
              double x = 0;
              if (!detail::read_whole(detail::without_plus(item), x) || !std::isfinite(x))
                detail::refuse(flag, text, "holds '" + item + "', not a finite number", expected);
              if (!(x >= lo && x <= hi)) detail::refuse(flag, text, "holds " + item + ", out of range", expected);
              list.push_back(x);
              if (comma == std::string::npos) break;
              start = comma + 1;
            }
            target = std::move(list);
          },
          detail::with_default(what, current))
      ->type_name("X1,X2,...");
}

/// A text flag or positional argument (no leading '-'): a file, a directory. An empty value is
/// refused; an empty default shows no default.
inline CLI::Option* add_text(CLI::App& app, const std::string& flag, std::string& target, const std::string& what) {
  return app
      .add_option_function<std::string>(
          flag,
          [&target, flag](const std::string& text) {
            if (text.empty()) throw CLI::ValidationError(flag + ": expected a non-empty value");
            target = text;
          },
          detail::with_default(what, target))
      ->type_name("TEXT");
}

/// --threads N: the threads inside each step (IntegratorParameters::threads); the trajectory is
/// the same bit for bit for any N (docs/threads.md).
inline CLI::Option* add_threads(CLI::App& app, int& threads) {
  return add_count(app, "--threads", threads, "threads inside each step (the same trajectory for any number)", 1,
                   IntegratorParameters::max_threads);
}

/// --noise cytosim|compensated: the step's noise (IntegratorParameters::noise, docs/numerics.md).
inline CLI::Option* add_noise(CLI::App& app, NoiseScheme& noise) {
  return add_choice(app, "--noise", noise, "the step's noise: cytosim (Cytosim's) or compensated (exact linear-mode variance at any --dt)",
                    {{"cytosim", NoiseScheme::cytosim}, {"compensated", NoiseScheme::compensated}});
}

/// --solid-motion best_fit|held: how solids are made rigid after the step
/// (IntegratorParameters::solid_motion, docs/numerics.md).
inline CLI::Option* add_solid_motion(CLI::App& app, SolidMotion& motion) {
  return add_choice(app, "--solid-motion", motion,
                    "how solids are made rigid after the step: best_fit (Cytosim's) or held (the step's exact turn, "
                    "keeping what holds them in place)",
                    {{"best_fit", SolidMotion::best_fit}, {"held", SolidMotion::held}});
}

}  // namespace acto::app
