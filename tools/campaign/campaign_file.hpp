#pragma once
// The campaign file (docs: /work/notes/campaign_formats.md, the contract with the workflow and the
// figures): "base" flags, a "grid" whose product gives the runs, explicit "points", "seeds" and the
// "record" settings, read with nlohmann-json and checked whole before anything is written: an
// unknown key, a bad value or an empty grid is an app::usage_error (exit 2) naming the key.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "acto_app/flags.hpp"
#include "acto_app/usage_error.hpp"
#include "campaign_flags.hpp"

namespace acto::campaign {

/// Flag name (without "--") -> its command-line text.
using FlagValues = std::map<std::string, std::string>;

struct Campaign {
  FlagValues base;
  std::vector<std::pair<std::string, std::vector<std::string>>> grid;  ///< sorted by flag name
  std::vector<FlagValues> points;
  std::vector<std::uint64_t> seeds;
  std::vector<std::string> record_args;  ///< the recording flags of every run, e.g. "--frame-interval", "1"
  bool periodic_checkpoints = false;     ///< record.checkpoint-interval > 0
};

namespace detail {

inline constexpr std::uint64_t max_seed = 10'000'000;  // acto_paper_scene's --seed range

inline const nlohmann::json& require_object(const nlohmann::json& value, const std::string& key) {
  if (!value.is_object()) refuse(key, value, "a JSON object");
  return value;
}

// An object of scene flags (base, a point): every key a known flag, every value good.
inline FlagValues read_flags(const nlohmann::json& object, const std::string& key) {
  FlagValues out;
  for (const auto& [name, value] : require_object(object, key).items()) {
    const std::string where = key + "." + name;
    if (name == "seed") throw app::usage_error(where + ": the seeds come from \"seeds\" (a count or a list)");
    const FlagSpec* spec = find_flag(scene_flags(), name);
    if (!spec) throw app::usage_error(where + ": unknown flag: expected " + flag_names(scene_flags()));
    out[name] = flag_value_text(where, *spec, value);
  }
  return out;
}

inline std::vector<std::pair<std::string, std::vector<std::string>>> read_grid(const nlohmann::json& grid) {
  std::vector<std::pair<std::string, std::vector<std::string>>> out;
  for (const auto& [name, values] : require_object(grid, "grid").items()) {  // nlohmann's objects iterate sorted by key
    const std::string where = "grid." + name;
    if (name == "seed") throw app::usage_error(where + ": the seeds come from \"seeds\" (a count or a list)");
    const FlagSpec* spec = find_flag(scene_flags(), name);
    if (!spec) throw app::usage_error(where + ": unknown flag: expected " + flag_names(scene_flags()));
    if (!values.is_array() || values.empty()) refuse(where, values, "a non-empty list of values (the grid's product would be empty)");
    std::vector<std::string> texts;
    for (std::size_t i = 0; i < values.size(); ++i) {
      texts.push_back(flag_value_text(where + "[" + std::to_string(i) + "]", *spec, values[i]));
      for (std::size_t j = 0; j < i; ++j)
        if (texts[j] == texts[i]) refuse(where + "[" + std::to_string(i) + "]", values[i], "a value not given before in " + where);
    }
    out.emplace_back(name, std::move(texts));
  }
  return out;
}

inline std::vector<std::uint64_t> read_seeds(const nlohmann::json& seeds) {
  std::vector<std::uint64_t> out;
  try {
    if (seeds.is_number()) {
      const auto n = app::parse_count("seeds", number_literal("seeds", seeds, "a count or a list of seeds"), std::uint64_t{1}, max_seed);
      for (std::uint64_t s = 1; s <= n; ++s) out.push_back(s);
      return out;
    }
    if (!seeds.is_array() || seeds.empty()) refuse("seeds", seeds, "a count >= 1 (seeds 1 to N) or a non-empty list of seeds");
    std::set<std::uint64_t> seen;
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      const std::string key = "seeds[" + std::to_string(i) + "]";
      const auto s = app::parse_count(key, number_literal(key, seeds[i], "a seed in [0, 10000000]"), std::uint64_t{0}, max_seed);
      if (!seen.insert(s).second) refuse(key, seeds[i], "a seed not given before");
      out.push_back(s);
    }
  } catch (const CLI::Error& e) {
    throw app::usage_error(e.what());
  }
  return out;
}

inline void read_record(const nlohmann::json& record, Campaign& c) {
  for (const auto& [name, value] : require_object(record, "record").items()) {
    const std::string where = "record." + name;
    const FlagSpec* spec = find_flag(record_flags(), name);
    if (!spec) throw app::usage_error(where + ": unknown setting: expected " + flag_names(record_flags()));
    const std::string text = flag_value_text(where, *spec, value);
    if (spec->kind == ValueKind::presence) {
      if (text == "true") c.record_args.push_back("--" + name);
    } else if (!(spec->kind == ValueKind::reals && text.empty())) {
      c.record_args.insert(c.record_args.end(), {"--" + name, text});
    }
    if (name == "checkpoint-interval") c.periodic_checkpoints = text != "0";
  }
}

}  // namespace detail

/// The campaign in `text` (a JSON file's content); app::usage_error "<source>: <key> ..." when refused.
inline Campaign parse_campaign(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw app::usage_error(source + ": not a JSON file: " + e.what());
  }
  try {
    if (!j.is_object()) throw app::usage_error("the campaign: expected a JSON object");
    for (const auto& [key, value] : j.items())
      if (key != "base" && key != "grid" && key != "points" && key != "seeds" && key != "record" && key != "description")
        throw app::usage_error(key + ": unknown key: expected base, grid, points, seeds, record or description");
    if (j.contains("description") && !j["description"].is_string()) detail::refuse("description", j["description"], "a text");
    Campaign c;
    if (j.contains("base")) c.base = detail::read_flags(j["base"], "base");
    if (j.contains("grid")) c.grid = detail::read_grid(j["grid"]);
    if (j.contains("points")) {
      if (!j["points"].is_array()) detail::refuse("points", j["points"], "a list of objects of flags");
      for (std::size_t i = 0; i < j["points"].size(); ++i) c.points.push_back(detail::read_flags(j["points"][i], "points[" + std::to_string(i) + "]"));
    }
    if (c.grid.empty() && c.points.empty())
      throw app::usage_error("grid: empty and no points: expected at least one flag with a list of values, or points");
    if (!j.contains("seeds")) throw app::usage_error("seeds: missing: expected a count (seeds 1 to N) or a list of seeds");
    c.seeds = detail::read_seeds(j["seeds"]);
    if (j.contains("record")) detail::read_record(j["record"], c);
    return c;
  } catch (const app::usage_error& e) {
    throw app::usage_error(source + ": " + e.what());
  }
}

}  // namespace acto::campaign
