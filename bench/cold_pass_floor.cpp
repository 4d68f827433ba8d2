// The floor of the cold pass: what allocating and writing the cold pass's result bytes costs with
// nothing else, in a fresh process (bench/cold_pass.py runs it):
//   meshq_cold_pass_floor [--threads=N] <bytes> <bytes> ...
// takes the bytes of each result in the order the cold pass requires them (its "result_bytes"),
// and for each one mallocs a buffer, advises huge pages for it as meshq does for large fresh
// buffers, and writes every double of it in a parallel loop (static split, so each thread
// first-touches its own half), keeping every buffer until the end as the pass keeps its results.
// No mesh and no geometry (only meshq's huge-page advice): the cost is page faults, the kernel's
// page zeroing and the writes. Prints one JSON object with the wall-clock and process CPU times
// of the whole and of each buffer (in the order of the byte counts: the floor of each cold
// require), and the peak resident size.

#include "geometrycentral/utilities/memory_advice.h"

#include <omp.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <utility>
#include <vector>

namespace {

double cpuMs() {
  rusage r{};
  getrusage(RUSAGE_SELF, &r);
  auto ms = [](const timeval& t) { return t.tv_sec * 1e3 + t.tv_usec * 1e-3; };
  return ms(r.ru_utime) + ms(r.ru_stime);
}

} // namespace

int main(int argc, char** argv) {
  std::vector<size_t> sizes;
  for (int i = 1; i < argc; i++) {
    if (std::strncmp(argv[i], "--threads=", 10) == 0) {
      omp_set_num_threads(std::atoi(argv[i] + 10));
    } else {
      char* end = nullptr;
      sizes.push_back(std::strtoull(argv[i], &end, 10));
      if (end == argv[i] || *end != '\0') {
        std::cerr << "not a byte count: '" << argv[i] << "'\n";
        return 2;
      }
    }
  }
  // Wake the thread team before timing, as the library's first parallel loop (in the load) does.
#pragma omp parallel
  { (void)omp_get_thread_num(); }

  const double cpuStart = cpuMs();
  const auto start = std::chrono::steady_clock::now();
  std::vector<double*> buffers;
  std::vector<std::pair<double, double>> each; // (wall, CPU) ms of each buffer
  size_t total = 0;
  for (size_t bytes : sizes) {
    const double bufferCpuStart = cpuMs();
    const auto bufferStart = std::chrono::steady_clock::now();
    const size_t n = bytes / sizeof(double);
    double* data = static_cast<double*>(std::malloc(n * sizeof(double) + 1));
    if (data == nullptr) {
      std::cerr << "allocation of " << bytes << " bytes failed\n";
      return 1;
    }
    geometrycentral::adviseHugePages(data, n * sizeof(double));
    const double value = double(buffers.size());
#pragma omp parallel for schedule(static)
    for (long long i = 0; i < (long long)n; i++) data[i] = value;
    buffers.push_back(data);
    total += n * sizeof(double);
    each.emplace_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - bufferStart).count(),
                      cpuMs() - bufferCpuStart);
  }
  const auto end = std::chrono::steady_clock::now();
  const double cpuEnd = cpuMs();

  // Read one slot of each buffer so the writes cannot be elided.
  double check = 0;
  for (double* data : buffers) check += data[0];
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::cout << "{\"implementation\": \"floor\", \"threads\": " << omp_get_max_threads()
            << ", \"pass\": {\"wall_ms\": " << std::chrono::duration<double, std::milli>(end - start).count()
            << ", \"cpu_ms\": " << cpuEnd - cpuStart << ", \"result_bytes\": " << total
            << "}, \"peak_rss_mb\": " << usage.ru_maxrss / 1024. << ", \"check\": " << check << ", \"quantities\": [";
  for (size_t i = 0; i < each.size(); i++) {
    std::cout << (i ? ", " : "") << "{\"name\": \"buffer " << i << "\", \"wall_ms\": " << each[i].first
              << ", \"cpu_ms\": " << each[i].second << ", \"result_bytes\": " << sizes[i] << "}";
  }
  std::cout << "]}" << std::endl;
  for (double* data : buffers) std::free(data);
  return 0;
}
