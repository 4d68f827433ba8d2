// The meshq command's OpenMP wait policy: passive (idle threads sleep at once) unless the user has
// set OMP_WAIT_POLICY or GOMP_SPINCOUNT. See docs/DESIGN.md, "Parallel loops", for the choice.
//
// GCC's OpenMP runtime (libgomp) reads both variables once, in its own initializer, which the
// dynamic loader runs when it loads libgomp: before main() and before any static initializer of
// this program, so a setenv() there would come too late. Functions in the executable's
// .preinit_array run before every shared library's initializer, with only this thread alive, so
// the variable set here is the one libgomp sees. (A shared library cannot have a .preinit_array;
// that is why this is the command's choice and not the library's.)

#include <cstdlib>

namespace {

void defaultToPassiveWaiting(int, char**, char**) {
  if (std::getenv("OMP_WAIT_POLICY") == nullptr && std::getenv("GOMP_SPINCOUNT") == nullptr) {
    setenv("OMP_WAIT_POLICY", "PASSIVE", 0);
  }
}

} // namespace

// Placed in .preinit_array by the attribute; `used` keeps the otherwise unreferenced pointer.
using PreinitFunction = void (*)(int, char**, char**);
__attribute__((section(".preinit_array"), used)) static PreinitFunction meshqPreinitWaitPolicy =
    defaultToPassiveWaiting;
