#pragma once
// An output file that appears complete or not at all: everything is written to a temporary file in
// the same directory, which commit() renames over the target. If commit() is never reached (an
// exception, a failed write), the destructor removes the temporary file, so no half-written output
// is ever left behind.

#include <fstream>
#include <string>

namespace meshq {
namespace cli {

class AtomicOutputFile {
public:
  // Throws "<path>: cannot write (<reason>)" if `path` is a directory or its directory does not
  // exist or is not writable: checked before any work, so a long computation is not wasted.
  static void checkTarget(const std::string& path);

  // Opens the temporary file; throws "<path>: cannot write (<reason>)".
  explicit AtomicOutputFile(const std::string& path);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::ostream& stream() { return out; }
  // Flushes, checks every write succeeded, and renames into place; throws on failure.
  void commit();

private:
  std::string targetPath;
  std::string temporaryPath;
  std::ofstream out;
  bool committed = false;
};

} // namespace cli
} // namespace meshq
