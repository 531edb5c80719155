#pragma once
// What a run's checkpoint says before a restart is tried: whether it is whole (acto's own magic
// and FNV-1a checksum, acto/io/checkpoint.hpp), and the seed, step, time and dt of its header
// (bytes 0-7 "ACTOCKPT", uint32 version, uint32 dimension, uint64 seed, uint64 step, double time,
// double dt from version 5 on; little-endian). A checkpoint that fails here starts its run afresh.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>

#include "acto/io/checkpoint.hpp"
#include "text_files.hpp"

namespace acto::campaign {

struct CheckpointState {
  bool present = false;
  bool readable = false;  ///< whole, of this format version, with its dt
  std::string problem;    ///< why not, when present but not readable
  std::uint32_t version = 0;
  std::uint64_t seed = 0, step = 0;
  double time = 0, dt = 0;
};

namespace detail {

template <class T>
T little_endian(std::string_view bytes, std::size_t at) {
  std::uint64_t u = 0;
  for (std::size_t i = sizeof(T); i-- > 0;) u = (u << 8) | static_cast<unsigned char>(bytes[at + i]);
  T value;
  if constexpr (sizeof(T) == 4) {
    const auto v = static_cast<std::uint32_t>(u);
    std::memcpy(&value, &v, 4);
  } else {
    std::memcpy(&value, &u, 8);
  }
  return value;
}

}  // namespace detail

inline CheckpointState inspect_checkpoint(const std::filesystem::path& path) {
  CheckpointState s;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return s;
  s.present = true;
  const auto bytes = read_text(path);
  constexpr std::size_t header = 48, checksum = 8;  // through dt, and the FNV-1a sum at the end
  const std::string_view magic = acto::detail::checkpoint_magic;
  if (!bytes) {
    s.problem = "cannot be read";
  } else if (bytes->size() < header + checksum || std::string_view(*bytes).substr(0, magic.size()) != magic) {
    s.problem = "not an acto checkpoint (bad magic or too short)";
  } else if (detail::little_endian<std::uint64_t>(*bytes, bytes->size() - checksum) !=
             acto::detail::fnv1a(std::string_view(*bytes).substr(0, bytes->size() - checksum))) {
    s.problem = "corrupt (checksum mismatch): truncated or altered";
  } else {
    s.version = detail::little_endian<std::uint32_t>(*bytes, 8);
    s.seed = detail::little_endian<std::uint64_t>(*bytes, 16);
    s.step = detail::little_endian<std::uint64_t>(*bytes, 24);
    s.time = detail::little_endian<double>(*bytes, 32);
    s.dt = detail::little_endian<double>(*bytes, 40);
    if (s.version < 5 || s.version > acto::detail::checkpoint_version)
      s.problem = "format version " + std::to_string(s.version) + " (expected 5 to " + std::to_string(acto::detail::checkpoint_version) + ")";
    else
      s.readable = true;
  }
  return s;
}

}  // namespace acto::campaign
