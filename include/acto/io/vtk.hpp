#pragma once
// Legacy-VTK polydata for ParaView: filaments as polylines, extra points (e.g. multilinker
// centres) as vertices, with a point field "kind" (0 filament vertex, 1 extra point).
#include <filesystem>
#include <ostream>
#include <vector>

#include "acto/core/vector.hpp"
#include "acto/graph/filament_snapshot.hpp"
#include "acto/io/atomic_file.hpp"

namespace acto::io {

inline void write_vtk(std::ostream& out, const FilamentSnapshot<3>& filaments, const std::vector<Vec3>& extra) {
  const std::size_t n = filaments.points.size() + extra.size();
  out << "# vtk DataFile Version 3.0\nacto snapshot\nASCII\nDATASET POLYDATA\nPOINTS " << n << " double\n";
  out.precision(9);
  for (const auto& p : filaments.points) out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for (const auto& p : extra) out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  const std::size_t f = filaments.filaments();
  out << "LINES " << f << ' ' << f + filaments.points.size() << '\n';
  for (std::size_t i = 0; i < f; ++i) {
    out << filaments.offsets[i + 1] - filaments.offsets[i];
    for (std::size_t k = filaments.offsets[i]; k < filaments.offsets[i + 1]; ++k) out << ' ' << k;
    out << '\n';
  }
  out << "VERTICES " << extra.size() << ' ' << 2 * extra.size() << '\n';
  for (std::size_t i = 0; i < extra.size(); ++i) out << "1 " << filaments.points.size() + i << '\n';
  out << "POINT_DATA " << n << "\nSCALARS kind int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) out << (i < filaments.points.size() ? 0 : 1) << '\n';
}

/// Writes the VTK file atomically.
inline void write_vtk(const std::filesystem::path& path, const FilamentSnapshot<3>& filaments, const std::vector<Vec3>& extra) {
  write_atomically(path, [&](std::ostream& out) { write_vtk(out, filaments, extra); });
}

}  // namespace acto::io
