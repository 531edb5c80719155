#pragma once
// A flat JSON object written key by key in insertion order; NaN and infinities become null
// (JSON has no such numbers), reals with 17 significant digits so they read back exactly.
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

namespace acto::io {

/// One-level JSON object of numbers.
class JsonObject {
 public:
  /// Adds a real; non-finite values are written as null.
  JsonObject& add(std::string_view key, double value) {
    if (!std::isfinite(value)) return raw(key, "null");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", value);
    return raw(key, buf);
  }
  /// Adds a count.
  JsonObject& add(std::string_view key, std::size_t value) { return raw(key, std::to_string(value)); }
  /// The object as text, e.g. {"nodes": 3, "density": null}.
  std::string str() const { return "{" + body_ + "}"; }

 private:
  JsonObject& raw(std::string_view key, std::string_view text) {
    if (!body_.empty()) body_ += ", ";
    body_ += '"';
    body_ += key;  // keys are the program's own identifiers: nothing to escape
    body_ += "\": ";
    body_ += text;
    return *this;
  }
  std::string body_;
};

}  // namespace acto::io
