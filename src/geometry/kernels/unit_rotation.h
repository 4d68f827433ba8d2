#pragma once
// The unit rotation between two tangent directions, for the transport kernels.

#include "geometrycentral/utilities/vector2.h"

namespace geometrycentral {
namespace surface {

// unit(to / from), the rotation (a unit complex number) taking direction `from` to direction
// `to`. Evaluated as unit(to · conj(from)), which points the same way (the quotient times the
// positive |from|²): one division and a square root instead of the quotient's two more. Its
// inverse is its conjugate. Zero, NaN or infinite input gives NaN, as the quotient does.
inline Vector2 unitRotationBetween(const Vector2& from, const Vector2& to) { return unit(to * from.conj()); }

} // namespace surface
} // namespace geometrycentral
