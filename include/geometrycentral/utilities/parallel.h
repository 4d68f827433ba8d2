#pragma once
// The number of threads meshq's parallel kernels (OpenMP) use: quantity kernels, operator
// assembly and parsing.
//
// Default: the OMP_NUM_THREADS environment variable if it is set, otherwise one thread per
// hardware thread. Results do not depend on the thread count: every parallel loop writes only its
// own elements and no floating-point sum is split across threads, so 1 and N threads give
// bitwise-identical numbers.
//
// The setting follows OpenMP's rules: it applies to the parallel work started from the thread
// that calls setNumThreads() (normally the main thread); threads started by the application keep
// the default.

namespace geometrycentral {

// n ≥ 1 uses n threads (1 runs everything serially); n ≤ 0 restores the default.
void setNumThreads(int n);

// The number of threads the next parallel kernel called from this thread will use.
int getNumThreads();

} // namespace geometrycentral
