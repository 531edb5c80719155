#pragma once
// Solid<Dim>: a rigid set of points moving as one body (SPEC §2). Points with a radius carry
// Stokes drag (6πηR translation, 8πηR³ rotation); massless points only carry forces (anchors).
#include <cstddef>
#include <vector>

#include <Eigen/Dense>

#include "acto/core/error.hpp"
#include "acto/core/units.hpp"
#include "acto/core/vector.hpp"

namespace acto {

namespace detail {
/// What the scene stores for one solid; the points live in the scene's flat storage.
template <int Dim>
struct SolidRecord {
  std::size_t first_point = 0;
  std::vector<double> radius;     ///< per point (µm); 0 = massless
  std::vector<Vec<Dim>> shape;    ///< reference shape, centred on its centroid
  double drag_translation = 0;    ///< 6πη ΣRᵢ (pN·s/µm)
  double drag_rotation = 0;       ///< Σ 8πηRᵢ³ + 6πηRᵢ|xᵢ − c|² (pN·µm·s), refreshed each step
  Vec<Dim> centre = Vec<Dim>::Zero();  ///< drag-weighted centre c, refreshed each step
  std::size_t num_points() const { return radius.size(); }
};

/// Rotation (Dim×Dim) best mapping the centred reference `shape` onto the centred current
/// points (Kabsch, Acta Cryst. A32, 922, 1976), proper (det = +1).
template <int Dim>
Eigen::Matrix<double, Dim, Dim> best_rotation(const std::vector<Vec<Dim>>& shape,
                                              const std::vector<Vec<Dim>>& current) {
  Eigen::Matrix<double, Dim, Dim> h = Eigen::Matrix<double, Dim, Dim>::Zero();
  for (std::size_t i = 0; i < shape.size(); ++i) h += current[i] * shape[i].transpose();
  Eigen::JacobiSVD<Eigen::Matrix<double, Dim, Dim>> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix<double, Dim, Dim> d = Eigen::Matrix<double, Dim, Dim>::Identity();
  d(Dim - 1, Dim - 1) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixU() * d * svd.matrixV().transpose();
}
}  // namespace detail

/// A view of one solid of a scene.
template <int Dim>
class Solid {
 public:
  Solid(const detail::SolidRecord<Dim>& record, const double* coordinates)
      : record_(&record), x_(coordinates) {}
  std::size_t num_points() const { return record_->num_points(); }
  std::size_t first_point() const { return record_->first_point; }
  double radius(std::size_t i) const { return record_->radius[i]; }
  ConstPointMap<Dim> point(std::size_t i) const {
    return ConstPointMap<Dim>(x_ + Dim * (record_->first_point + i));
  }
  /// Translational drag 6πη ΣRᵢ (pN·s/µm).
  double drag_translation() const { return record_->drag_translation; }
  /// Rotational drag about the centre (pN·µm·s).
  double drag_rotation() const { return record_->drag_rotation; }
  /// Drag-weighted centre.
  Vec<Dim> centre() const {
    Vec<Dim> c = Vec<Dim>::Zero();
    double w = 0;
    for (std::size_t i = 0; i < num_points(); ++i) {
      c += record_->radius[i] * point(i);
      w += record_->radius[i];
    }
    return c / w;
  }

 private:
  const detail::SolidRecord<Dim>* record_;
  const double* x_;
};

}  // namespace acto
