#include "atomic_output.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <signal.h>
#include <unistd.h>

namespace meshq {
namespace cli {

namespace fs = std::filesystem;

namespace {

std::runtime_error cannotWrite(const std::string& path, const std::string& reason) {
  return std::runtime_error(path + ": cannot write (" + reason + ")");
}

// ---- The temporary files a signal must remove. Fixed storage, so the handler touches no
// allocator: a slot's path is written while the slot is free, then the slot is marked used; the
// handler only reads used slots. A path that does not fit, or a ninth open output, is not listed
// (the destructor still removes it on an ordinary failure).
constexpr int kSlots = 8;
constexpr size_t kPathCapacity = 4096;
char temporaryPaths[kSlots][kPathCapacity];
volatile std::sig_atomic_t slotUsed[kSlots];
const int kCleanedSignals[] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void removeTemporariesAndReraise(int signalNumber) {
  const int savedErrno = errno;
  for (int i = 0; i < kSlots; i++) {
    if (slotUsed[i]) unlink(temporaryPaths[i]);
  }
  errno = savedErrno;
  std::signal(signalNumber, SIG_DFL);
  std::raise(signalNumber);
}

// Installs the handler once, leaving signals that were ignored (e.g. under nohup) ignored.
void installSignalHandlers() {
  static bool installed = false;
  if (installed) return;
  installed = true;
  for (int signalNumber : kCleanedSignals) {
    struct sigaction current;
    if (sigaction(signalNumber, nullptr, &current) != 0 || current.sa_handler == SIG_IGN) continue;
    struct sigaction action;
    std::memset(&action, 0, sizeof action);
    action.sa_handler = removeTemporariesAndReraise;
    sigemptyset(&action.sa_mask);
    for (int other : kCleanedSignals) sigaddset(&action.sa_mask, other); // one cleanup at a time
    sigaction(signalNumber, &action, nullptr);
  }
}

int registerTemporary(const std::string& path) {
  if (path.size() >= kPathCapacity) return -1;
  installSignalHandlers();
  for (int i = 0; i < kSlots; i++) {
    if (slotUsed[i]) continue;
    std::memcpy(temporaryPaths[i], path.c_str(), path.size() + 1);
    std::atomic_signal_fence(std::memory_order_seq_cst); // the path is complete before the slot is used
    slotUsed[i] = 1;
    return i;
  }
  return -1;
}

void unregisterTemporary(int slot) {
  if (slot >= 0) slotUsed[slot] = 0;
  std::atomic_signal_fence(std::memory_order_seq_cst);
}

// Removes ".<name>.meshq-<pid>.tmp" beside `target` for every pid that is not this process and is
// no longer alive (kill(pid, 0) fails with ESRCH; a live process of another user answers EPERM and
// keeps its file).
void removeStaleTemporaries(const fs::path& target) {
  const std::string prefix = "." + target.filename().string() + ".meshq-";
  const std::string suffix = ".tmp";
  fs::path directory = target.parent_path();
  std::error_code ec;
  for (fs::directory_iterator it(directory.empty() ? fs::path(".") : directory, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) {
      continue;
    }
    const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    if (digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const long pid = std::stol(digits);
    if (pid <= 0 || pid == static_cast<long>(getpid())) continue;
    if (kill(pid_t(pid), 0) != 0 && errno == ESRCH) {
      std::error_code ignored;
      fs::remove(it->path(), ignored);
    }
  }
}

} // namespace

std::string AtomicOutputFile::temporaryPathFor(const std::string& path, long pid) {
  fs::path target(path);
  // A hidden name beside the target, unique per process, so the final rename stays within one
  // file system and is atomic.
  return (target.parent_path() / ("." + target.filename().string() + ".meshq-" + std::to_string(pid) + ".tmp"))
      .string();
}

void AtomicOutputFile::checkTarget(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw cannotWrite(path, "it is a directory");
  fs::path directory = fs::path(path).parent_path();
  if (directory.empty()) directory = ".";
  if (!fs::is_directory(directory, ec)) throw cannotWrite(path, "no directory " + directory.string());
  if (access(directory.c_str(), W_OK) != 0) throw cannotWrite(path, std::strerror(errno));
}

AtomicOutputFile::AtomicOutputFile(const std::string& path) : targetPath(path) {
  checkTarget(path);
  removeStaleTemporaries(fs::path(path));
  temporaryPath = temporaryPathFor(path, static_cast<long>(getpid()));
  signalSlot = registerTemporary(temporaryPath); // before the file exists, so no moment is unprotected
  errno = 0;
  out.open(temporaryPath, std::ios::binary | std::ios::trunc);
  if (!out) {
    unregisterTemporary(signalSlot);
    throw cannotWrite(path, errno ? std::strerror(errno) : "cannot create a file there");
  }
}

AtomicOutputFile::~AtomicOutputFile() {
  if (committed) return;
  if (out.is_open()) out.close();
  std::remove(temporaryPath.c_str());
  unregisterTemporary(signalSlot);
}

void AtomicOutputFile::commit() {
  errno = 0;
  out.flush();
  if (!out) throw cannotWrite(targetPath, errno ? std::strerror(errno) : "write failed");
  out.close();
  if (out.fail()) throw cannotWrite(targetPath, "closing the file failed");
  if (std::rename(temporaryPath.c_str(), targetPath.c_str()) != 0) {
    throw cannotWrite(targetPath, std::strerror(errno));
  }
  committed = true;
  unregisterTemporary(signalSlot);
}

} // namespace cli
} // namespace meshq
