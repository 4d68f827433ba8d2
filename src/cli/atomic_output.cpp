#include "atomic_output.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <unistd.h>

namespace meshq {
namespace cli {

namespace fs = std::filesystem;

namespace {

std::runtime_error cannotWrite(const std::string& path, const std::string& reason) {
  return std::runtime_error(path + ": cannot write (" + reason + ")");
}

} // namespace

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
  fs::path target(path);
  // A hidden name beside the target, unique per process, so the final rename stays within one
  // file system and is atomic.
  fs::path temporary = target.parent_path() / ("." + target.filename().string() + ".meshq-" +
                                               std::to_string(static_cast<long>(getpid())) + ".tmp");
  temporaryPath = temporary.string();
  errno = 0;
  out.open(temporaryPath, std::ios::binary | std::ios::trunc);
  if (!out) throw cannotWrite(path, errno ? std::strerror(errno) : "cannot create a file there");
}

AtomicOutputFile::~AtomicOutputFile() {
  if (committed) return;
  if (out.is_open()) out.close();
  std::remove(temporaryPath.c_str());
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
}

} // namespace cli
} // namespace meshq
