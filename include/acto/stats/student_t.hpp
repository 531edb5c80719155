#pragma once
// Quantiles of Student's t distribution (Student 1908, Biometrika 6, 1), for confidence bands of a
// mean. Boost.Math's students_t: header-only and installed with Boost, so acto adds no dependency.
#include <boost/math/distributions/students_t.hpp>

#include "acto/core/error.hpp"

namespace acto {

/// The p-quantile of Student's t distribution with `dof` > 0 degrees of freedom, p in (0, 1)
/// (scipy.stats.t.ppf(p, dof)).
inline double student_t_quantile(double p, double dof) {
  if (!(p > 0 && p < 1)) throw_parameter("probability", p, "a value in (0, 1)");
  require_positive("degrees of freedom", dof);
  return boost::math::quantile(boost::math::students_t_distribution<double>(dof), p);
}

}  // namespace acto
