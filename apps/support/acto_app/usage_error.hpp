#pragma once
// acto::app::usage_error: bad input that no single flag's check can see (a combination of flags,
// an output path that cannot be written); acto::app::run turns it into exit status 2.
#include <stdexcept>

namespace acto::app {

/// Bad input found after parsing; the message names the flags at fault. Always exit status 2.
class usage_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace acto::app
