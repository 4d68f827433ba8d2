#pragma once
// Which bare kernel mirrors which benchmark case, and how a bare result is checked against meshq.

#include "bare/bare_kernels.h"

#include <string>

namespace bench {

// The bare kernel for a quantity case, or nullptr (vertexPositions, polygonVertexConnectionLaplacian).
BareKernel bareKernel(const std::string& caseName);

// Computes (recursively, untimed) the bare results of the case's dependencies into inputs.
void computeBareDependencies(const BareMesh& mesh, const std::string& caseName, BareInputs& inputs);

// max |bare − meshq| / max |meshq| over the quantity's live entries (or every matrix entry), with
// NaN = NaN and ±inf = ±inf; +inf if the patterns of non-finite values differ. The geometry must
// hold the computed quantity.
double relativeDifferenceToMeshq(const std::string& caseName, VertexPositionGeometry& geometry, const BareMesh& mesh,
                                 const BareValue& bare);

} // namespace bench
