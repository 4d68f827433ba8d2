#pragma once
// IntrinsicGeometryInterface: everything computable from edge lengths alone — lengths, areas,
// angles, cotan weights, angle-defect curvature, tangent spaces, transport and the intrinsic
// sparse operators. Conventions (each stated where it is computed, see docs/CONVENTIONS.md):
// curvatures are integrated, K = 0 at boundary vertices, boundary corner angles are scaled to
// sum to π, cotan weights are ½cot, Laplacians are positive semidefinite. Quantities marked
// "triangles" throw std::runtime_error naming the quantity and the first non-triangular face.

#include "geometrycentral/numerical/linear_algebra_types.h"
#include "geometrycentral/surface/base_geometry_interface.h"
#include "geometrycentral/utilities/vector2.h"

#include <complex>

namespace geometrycentral {
namespace surface {

class IntrinsicGeometryInterface : public BaseGeometryInterface {
protected:
  IntrinsicGeometryInterface(SurfaceMesh& mesh);

public:
  virtual ~IntrinsicGeometryInterface() {}

  // Groups the eight DEC operators below under one require.
  void requireDECOperators() { DECOperatorsQ.require(); }
  void unrequireDECOperators() { DECOperatorsQ.unrequire(); }

  using RealSparse = Eigen::SparseMatrix<double>;
  using ComplexSparse = Eigen::SparseMatrix<std::complex<double>>;

  // ---- Lengths, areas, angles, angle-defect curvature, tangent spaces and transport, the intrinsic
  // operators and the DEC operators: one row each in meshq/quantity_list.h (MESHQ_INTRINSIC_QUANTITIES),
  // which gives every quantity's member name, type, definition and whether it needs triangles.
  // Operators number rows and columns by the dense index quantities.
  MESHQ_INTRINSIC_QUANTITIES(MESHQ_DECLARE_LISTED_QUANTITY)

protected:
  virtual void computeDECOperators();
  DependentQuantityGroup<RealSparse> DECOperatorsQ{{MESHQ_INTRINSIC_QUANTITIES(MESHQ_ADDRESS_IF_DECOperators)},
                                                  [this]() {
                                                    if (!computeOnCompactCopy(DECOperatorsQ)) computeDECOperators();
                                                  },
                                                  quantities, cacheMutex};
};

} // namespace surface
} // namespace geometrycentral
