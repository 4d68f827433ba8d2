#include "geometry/kernels/scale_safe.h"

namespace geometrycentral {
namespace surface {

Vector3 unitRescaled(const Vector3& v) {
  const Vector3 w = ldexp(v, -rescaleExponent(maxAbsComponent(v)));
  return w / w.norm();
}

double normRescaled(const Vector3& v) {
  const int k = rescaleExponent(maxAbsComponent(v));
  return std::ldexp(ldexp(v, -k).norm(), k);
}

} // namespace surface
} // namespace geometrycentral
