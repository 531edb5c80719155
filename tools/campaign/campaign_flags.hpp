#pragma once
// The acto_paper_scene flags a campaign file may set (docs: `acto_paper_scene --help`), each with
// the same range as the program's own check, and the text a JSON value stands for on the program's
// command line: integers as digits, reals as their shortest exact text, switches as on|off. A bad
// value is refused naming its key ("grid.valency[1] = 9 is out of range: expected an integer in
// [2, 7]"), before any run starts rather than in each run's log.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "acto/graph/order_parameters.hpp"
#include "acto_app/flags.hpp"
#include "acto_app/usage_error.hpp"
#include "text_files.hpp"

namespace acto::campaign {

enum class ValueKind {
  count,         ///< an integer in [lo, hi]
  positive,      ///< a finite real > 0
  non_negative,  ///< a finite real >= 0
  bounded,       ///< a real in [min, max]
  choice,        ///< one of `choices`
  on_off,        ///< "on", "off", true or false; written on|off
  reals,         ///< a list of reals >= 0, written comma-separated
  presence       ///< true or false: the flag given alone, or not at all
};

struct FlagSpec {
  std::string_view name;  ///< without the leading "--"
  ValueKind kind;
  std::int64_t lo = 0, hi = 0;            ///< count
  std::vector<std::string_view> choices;  ///< choice
  double min = 0, max = 0;                ///< bounded
};

namespace detail {
inline FlagSpec plain(std::string_view name, ValueKind kind) { return {name, kind, 0, 0, {}, 0, 0}; }
inline FlagSpec count(std::string_view name, std::int64_t lo, std::int64_t hi) { return {name, ValueKind::count, lo, hi, {}, 0, 0}; }
inline FlagSpec choice(std::string_view name, std::vector<std::string_view> choices) {
  return {name, ValueKind::choice, 0, 0, std::move(choices), 0, 0};
}
inline FlagSpec bounded(std::string_view name, double min, double max) { return {name, ValueKind::bounded, 0, 0, {}, min, max}; }
}  // namespace detail

/// The scene and run flags of base, grid and points (the seed comes from "seeds").
inline const std::vector<FlagSpec>& scene_flags() {
  using namespace detail;
  constexpr std::int64_t most = 10'000'000;  // acto_paper_scene's bound on every population
  static const std::vector<FlagSpec> flags = {
      plain("box", ValueKind::positive),
      count("crosslinkers", 0, most),
      plain("cutoff", ValueKind::positive),
      plain("dt", ValueKind::positive),
      choice("eliminate-solids", {"auto", "on", "off", "coarse"}),
      count("filaments", 1, most),
      count("motors", 0, most),
      count("multilinkers", 0, most),
      choice("solver", {"cg", "bicgstab"}),
      plain("steric", ValueKind::on_off),
      plain("time", ValueKind::positive),
      count("valency", 2, 7),  // acto::PaperParameters::min_valency, max_valency
  };
  return flags;
}

/// The recording settings of "record", the same for every run: the analysis's betweenness with
/// them, since sampled betweenness adds columns and `collect` needs every run's columns alike.
inline const std::vector<FlagSpec>& record_flags() {
  using namespace detail;
  using S = OrderParameterSettings;  // acto_paper_scene's ranges (acto_app/analysis_flags.hpp)
  static const std::vector<FlagSpec> flags = {
      choice("betweenness", {"exact", "sampled"}),
      plain("checkpoint-interval", ValueKind::non_negative),
      bounded("delta", S::min_delta, S::max_delta),
      bounded("epsilon", S::min_epsilon, S::max_epsilon),
      plain("frame-interval", ValueKind::positive),
      plain("graphml-at", ValueKind::reals),
      plain("record-interval", ValueKind::positive),
      plain("vtk", ValueKind::presence),
  };
  return flags;
}

/// The spec named `name` in `flags`, or null.
inline const FlagSpec* find_flag(const std::vector<FlagSpec>& flags, std::string_view name) {
  for (const auto& f : flags)
    if (f.name == name) return &f;
  return nullptr;
}

/// "a, b or c": the names of `flags`, for messages.
inline std::string flag_names(const std::vector<FlagSpec>& flags) {
  std::string out;
  for (std::size_t i = 0; i < flags.size(); ++i)
    out += (i == 0 ? "" : i + 1 == flags.size() ? " or " : ", ") + std::string(flags[i].name);
  return out;
}

namespace detail {

[[noreturn]] inline void refuse(const std::string& key, const nlohmann::json& value, const std::string& expected) {
  throw app::usage_error(key + " = " + value.dump() + ": expected " + expected);
}

// A JSON number as the text it was written with, or near enough: integers as digits, reals as their
// shortest exact text; anything else refused.
inline std::string number_literal(const std::string& key, const nlohmann::json& value, const std::string& expected) {
  if (value.is_number_unsigned()) return std::to_string(value.get<std::uint64_t>());
  if (value.is_number_integer()) return std::to_string(value.get<std::int64_t>());
  if (value.is_number_float()) return number_text(value.get<double>());
  refuse(key, value, expected);
}

// A finite real that `inside` accepts; `expected` says which, as acto_paper_scene's flag does.
template <class Inside>
std::string real_text(const std::string& key, const nlohmann::json& value, const std::string& expected, Inside inside) {
  const std::string text = number_literal(key, value, "a number (" + expected + ")");
  const double x = app::parse_real(key, text, expected);
  if (!inside(x)) throw app::usage_error(key + " = " + text + " is out of range: expected " + expected);
  return number_text(x);
}
inline std::string positive_text(const std::string& key, const nlohmann::json& value) {
  return real_text(key, value, "a finite value > 0", [](double x) { return x > 0; });
}
inline std::string non_negative_text(const std::string& key, const nlohmann::json& value) {
  return real_text(key, value, "a finite value >= 0", [](double x) { return x >= 0; });
}
inline std::string bounded_text(const std::string& key, const nlohmann::json& value, double min, double max) {
  const std::string expected = "a value in [" + app::detail::shortest(min) + ", " + app::detail::shortest(max) + "]";
  return real_text(key, value, expected, [=](double x) { return x >= min && x <= max; });
}

}  // namespace detail

/// The command-line text of `value` for flag `spec`; app::usage_error naming `key` when refused.
inline std::string flag_value_text(const std::string& key, const FlagSpec& spec, const nlohmann::json& value) {
  try {
    switch (spec.kind) {
      case ValueKind::count: {
        const std::string expected = "an integer in [" + std::to_string(spec.lo) + ", " + std::to_string(spec.hi) + "]";
        return std::to_string(app::parse_count(key, detail::number_literal(key, value, expected), spec.lo, spec.hi));
      }
      case ValueKind::positive: return detail::positive_text(key, value);
      case ValueKind::non_negative: return detail::non_negative_text(key, value);
      case ValueKind::bounded: return detail::bounded_text(key, value, spec.min, spec.max);
      case ValueKind::choice: {
        std::string expected;
        for (std::size_t c = 0; c < spec.choices.size(); ++c)
          expected += (c == 0 ? "" : c + 1 == spec.choices.size() ? " or " : ", ") + std::string(spec.choices[c]);
        if (value.is_string())
          for (const auto c : spec.choices)
            if (value.get<std::string>() == c) return std::string(c);
        detail::refuse(key, value, expected);
      }
      case ValueKind::on_off:
        if (value.is_boolean()) return value.get<bool>() ? "on" : "off";
        if (value.is_string() && (value.get<std::string>() == "on" || value.get<std::string>() == "off")) return value.get<std::string>();
        detail::refuse(key, value, "\"on\", \"off\", true or false");
      case ValueKind::reals: {
        if (!value.is_array()) detail::refuse(key, value, "a list of times >= 0");
        std::string text;
        for (std::size_t i = 0; i < value.size(); ++i)
          text += (i ? "," : "") + detail::non_negative_text(key + "[" + std::to_string(i) + "]", value[i]);
        return text;
      }
      case ValueKind::presence:
        if (!value.is_boolean()) detail::refuse(key, value, "true or false");
        return value.get<bool>() ? "true" : "false";
    }
  } catch (const CLI::Error& e) {  // parse_count / parse_real: "<key> = <text> is out of range: ..."
    throw app::usage_error(e.what());
  }
  detail::refuse(key, value, "a value");
}

}  // namespace acto::campaign
