#include "geometrycentral/utilities/parallel.h"

#include <omp.h>

namespace geometrycentral {
namespace {

// The thread count before any setNumThreads() call: OMP_NUM_THREADS or the hardware threads,
// as the OpenMP runtime resolved them when it started.
const int defaultNumThreads = omp_get_max_threads();

} // namespace

void setNumThreads(int n) { omp_set_num_threads(n >= 1 ? n : defaultNumThreads); }

int getNumThreads() { return omp_get_max_threads(); }

} // namespace geometrycentral
