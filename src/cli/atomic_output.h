#pragma once
// An output file that appears complete or not at all: everything is written to a temporary file in
// the same directory, ".<name>.meshq-<pid>.tmp", which commit() renames over the target. If
// commit() is never reached (an exception, a failed write), the destructor removes the temporary
// file, so no half-written output is ever left behind.
//
// Interrupted runs: while a temporary file exists its path is in a fixed table that a SIGINT,
// SIGTERM or SIGHUP handler reads; the handler unlinks every listed file (unlink is
// async-signal-safe), restores the default action and re-raises the signal, so the process still
// ends as killed by it. A run killed without a chance to clean up (SIGKILL, a power cut) leaves its
// temporary file; the next run writing the same output removes such stale files of that output —
// only those whose process id is no longer alive.

#include <fstream>
#include <string>

namespace meshq {
namespace cli {

class AtomicOutputFile {
public:
  // Throws "<path>: cannot write (<reason>)" if `path` is a directory or its directory does not
  // exist or is not writable: checked before any work, so a long computation is not wasted.
  static void checkTarget(const std::string& path);

  // Removes stale temporary files of `path` (above), then opens this run's temporary file; throws
  // "<path>: cannot write (<reason>)".
  explicit AtomicOutputFile(const std::string& path);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::ostream& stream() { return out; }
  // Flushes, checks every write succeeded, and renames into place; throws on failure.
  void commit();

  // The temporary file name of `path` for process `pid`.
  static std::string temporaryPathFor(const std::string& path, long pid);

private:
  std::string targetPath;
  std::string temporaryPath;
  std::ofstream out;
  int signalSlot = -1; // the entry in the signal handler's table, −1 if none
  bool committed = false;
};

} // namespace cli
} // namespace meshq
