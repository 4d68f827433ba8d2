// libFuzzer target for the PLY reader (see fuzz_target.h for what is checked).
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return meshq_fuzz::fuzzOne(data, size, "ply", true);
}
