#pragma once
// frames/NNNNNN.csv: every filament's vertices at one time, `filament,vertex,x,y[,z]` in µm.
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <string>

#include "acto/graph/filament_snapshot.hpp"
#include "acto/io/atomic_file.hpp"

namespace acto::record {

/// The file name of frame `number` (six digits, so that names sort in time order).
inline std::string numbered(std::size_t number, const char* extension) {
  char name[40];
  std::snprintf(name, sizeof name, "%06zu.%s", number, extension);
  return name;
}

template <int Dim>
void write_frame_csv(std::ostream& out, const FilamentSnapshot<Dim>& snapshot) {
  out << (Dim == 3 ? "filament,vertex,x,y,z\n" : "filament,vertex,x,y\n");
  out.precision(9);
  for (std::size_t f = 0; f < snapshot.filaments(); ++f) {
    const auto vertices = snapshot.filament(f);
    for (std::size_t i = 0; i < vertices.size(); ++i) {
      out << f << ',' << i;
      for (int d = 0; d < Dim; ++d) out << ',' << vertices[i][d];
      out << '\n';
    }
  }
}

template <int Dim>
void write_frame_csv(const std::filesystem::path& path, const FilamentSnapshot<Dim>& snapshot) {
  io::write_atomically(path, [&](std::ostream& out) { write_frame_csv(out, snapshot); });
}

}  // namespace acto::record
