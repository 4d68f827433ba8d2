#include "geometrycentral/utilities/utilities.h"

namespace geometrycentral {

std::mt19937 util_mersenne_twister(std::random_device{}());

} // namespace geometrycentral
