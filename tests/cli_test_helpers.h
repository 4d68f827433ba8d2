#pragma once
// Helpers for the tests/cli_*_test.cpp files: run the built `meshq` binary as a subprocess, write
// generated meshes to files, and read back what the tool writes with parsers written here,
// independently of the tool's own writers (CSV, NPY, PLY, Matrix Market; PNG through libpng).

#include "test_support.h"

#include "geometrycentral/surface/meshio.h"
#include "geometrycentral/utilities/vector3.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace meshq_cli_test {

namespace fs = std::filesystem;
using meshq_test::TestMesh;

// ---- Running the tool.

struct CliResult {
  int exitCode = -1; // −1 if it did not exit normally (e.g. crashed)
  std::string out, err;
  // stderr split into lines (without the newlines).
  std::vector<std::string> errLines() const {
    std::vector<std::string> lines;
    std::istringstream in(err);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
};

inline std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh directory under the system temp directory, removed with everything in it.
class TempDir {
public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "meshq-cli-test-XXXXXX").string();
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    if (!mkdtemp(buffer.data())) throw std::runtime_error("mkdtemp failed");
    root = buffer.data();
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
  std::string path(const std::string& name) const { return (fs::path(root) / name).string(); }
  // Every entry of the directory (hidden temporary files included).
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(root)) names.push_back(entry.path().filename().string());
    return names;
  }
  std::string root;
};

// How to start the tool: standard input from a file (default /dev/null), extra environment
// variables ("NAME=value", added to this process's environment).
struct CliLaunch {
  std::string stdinPath = "/dev/null";
  std::vector<std::string> environment;
};

// Starts the meshq binary with `args` (posix_spawn, so nothing unsafe runs between fork and exec
// in this multi-threaded process), stdout and stderr to the given files; returns its pid.
inline pid_t startCli(const std::vector<std::string>& args, const std::string& outPath, const std::string& errPath,
                      const CliLaunch& launch = {}) {
  std::string program = MESHQ_CLI_PATH;
  std::vector<std::string> copies = args;
  std::vector<char*> argv{program.data()};
  for (std::string& a : copies) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> environment = launch.environment;
  std::vector<char*> envp;
  for (std::string& e : environment) envp.push_back(e.data());
  for (char** e = environ; *e; e++) envp.push_back(*e);
  envp.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, launch.stdinPath.c_str(), O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid;
  int spawned = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw std::runtime_error("cannot run " + program);
  return pid;
}

// Runs the meshq binary with `args` to completion; stdout and stderr go to files, read back
// afterwards.
inline CliResult runCli(const std::vector<std::string>& args, const CliLaunch& launch = {}) {
  static TempDir captureDir;
  static int counter = 0;
  std::string outPath = captureDir.path("out" + std::to_string(counter));
  std::string errPath = captureDir.path("err" + std::to_string(counter));
  counter++;
  pid_t pid = startCli(args, outPath, errPath, launch);
  int status = 0;
  waitpid(pid, &status, 0);
  CliResult result;
  result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = readFile(outPath);
  result.err = readFile(errPath);
  return result;
}

// Success: exit 0 and nothing on stderr.
inline ::testing::AssertionResult succeeded(const CliResult& r) {
  if (r.exitCode == 0 && r.err.empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "exit " << r.exitCode << ", stderr: " << r.err;
}

// ---- Input meshes.

// OBJ text of a generated surface (positions at %.17g, so the tool reads the same doubles).
inline void writeObj(const std::string& path, const TestMesh& mesh) {
  std::ofstream out(path);
  char line[128];
  for (const geometrycentral::Vector3& p : mesh.positions) {
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", p.x, p.y, p.z);
    out << line;
  }
  for (const std::vector<size_t>& face : mesh.polygons) {
    out << "f";
    for (size_t v : face) out << " " << v + 1;
    out << "\n";
  }
}

// ---- Parsers for what the tool writes.

inline double parseNumber(const std::string& token) {
  char* end = nullptr;
  double x = std::strtod(token.c_str(), &end); // accepts nan, inf, -inf
  if (end == token.c_str() || *end != '\0') throw std::runtime_error("not a number: '" + token + "'");
  return x;
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  size_t column(const std::string& name) const {
    for (size_t i = 0; i < header.size(); i++) {
      if (header[i] == name) return i;
    }
    throw std::runtime_error("no column " + name);
  }
};

inline std::vector<std::string> splitOn(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, separator)) fields.push_back(field);
  return fields;
}

inline Csv parseCsv(const std::string& text) {
  Csv csv;
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error("empty CSV");
  csv.header = splitOn(line, ',');
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (const std::string& field : splitOn(line, ',')) row.push_back(parseNumber(field));
    if (row.size() != csv.header.size()) throw std::runtime_error("CSV row of the wrong width: " + line);
    csv.rows.push_back(row);
  }
  return csv;
}

template <typename T>
T readLittleEndian(const std::string& bytes, size_t offset) {
  if (offset + sizeof(T) > bytes.size()) throw std::runtime_error("truncated binary data");
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof(T)); // the test machines are little-endian
  return value;
}

struct Npy {
  std::string header;
  size_t dataOffset = 0;
  std::vector<size_t> shape;
  std::vector<double> data;
};

// NPY version 1.0 with dtype '<f8' in C order; checks the magic, the 64-byte alignment and the size.
inline Npy parseNpy(const std::string& bytes) {
  Npy npy;
  if (bytes.compare(0, 6, "\x93NUMPY") != 0) throw std::runtime_error("bad NPY magic");
  if (bytes[6] != 1 || bytes[7] != 0) throw std::runtime_error("not NPY version 1.0");
  uint16_t headerLength = readLittleEndian<uint16_t>(bytes, 8);
  npy.dataOffset = 10 + headerLength;
  npy.header = bytes.substr(10, headerLength);
  if (npy.dataOffset % 64 != 0) throw std::runtime_error("NPY data not 64-byte aligned");
  if (npy.header.back() != '\n') throw std::runtime_error("NPY header does not end with a newline");
  if (npy.header.find("'descr': '<f8'") == std::string::npos) throw std::runtime_error("dtype is not <f8");
  if (npy.header.find("'fortran_order': False") == std::string::npos) throw std::runtime_error("not C order");
  size_t open = npy.header.find("'shape': (");
  if (open == std::string::npos) throw std::runtime_error("no shape");
  size_t close = npy.header.find(')', open);
  std::string inside = npy.header.substr(open + 10, close - open - 10);
  size_t count = 1;
  for (const std::string& field : splitOn(inside, ',')) {
    if (field.find_first_not_of(' ') == std::string::npos) continue;
    npy.shape.push_back(std::stoul(field));
    count *= npy.shape.back();
  }
  if (bytes.size() != npy.dataOffset + 8 * count) throw std::runtime_error("NPY data size does not match the shape");
  for (size_t i = 0; i < count; i++) npy.data.push_back(readLittleEndian<double>(bytes, npy.dataOffset + 8 * i));
  return npy;
}

struct Ply {
  std::string format; // ascii | binary_little_endian
  std::vector<std::string> vertexProperties, faceProperties; // scalar property names in order
  std::vector<std::vector<double>> vertexValues, faceValues;  // [element][property]
  std::vector<std::vector<size_t>> faces;
};

// The PLY layout the tool writes: vertex element of double properties, then a face element with one
// `list uchar|uint int|uint vertex_indices` followed by double properties.
inline Ply parsePly(const std::string& bytes) {
  Ply ply;
  size_t end = bytes.find("end_header\n");
  if (bytes.compare(0, 4, "ply\n") != 0 || end == std::string::npos) throw std::runtime_error("not a PLY file");
  std::istringstream header(bytes.substr(0, end));
  std::string line, element, countType = "uchar";
  size_t nVertices = 0, nFaces = 0;
  while (std::getline(header, line)) {
    std::vector<std::string> t = splitOn(line, ' ');
    if (t.empty()) continue;
    if (t[0] == "format") ply.format = t[1];
    if (t[0] == "element") {
      element = t[1];
      (element == "vertex" ? nVertices : nFaces) = std::stoul(t[2]);
    }
    if (t[0] == "property" && t[1] == "list") {
      countType = t[2];
      if (t[4] != "vertex_indices") throw std::runtime_error("unexpected list " + t[4]);
    } else if (t[0] == "property") {
      if (t[1] != "double") throw std::runtime_error("property type is not double: " + line);
      (element == "vertex" ? ply.vertexProperties : ply.faceProperties).push_back(t[2]);
    }
  }
  size_t offset = end + std::string("end_header\n").size();
  if (ply.format == "ascii") {
    std::istringstream body(bytes.substr(offset));
    std::string token;
    auto next = [&]() {
      if (!(body >> token)) throw std::runtime_error("truncated PLY body");
      return parseNumber(token);
    };
    for (size_t v = 0; v < nVertices; v++) {
      std::vector<double> row;
      for (size_t k = 0; k < ply.vertexProperties.size(); k++) row.push_back(next());
      ply.vertexValues.push_back(row);
    }
    for (size_t f = 0; f < nFaces; f++) {
      size_t degree = size_t(next());
      std::vector<size_t> face;
      for (size_t k = 0; k < degree; k++) face.push_back(size_t(next()));
      ply.faces.push_back(face);
      std::vector<double> row;
      for (size_t k = 0; k < ply.faceProperties.size(); k++) row.push_back(next());
      ply.faceValues.push_back(row);
    }
    if (body >> token) throw std::runtime_error("extra data after the PLY body");
  } else if (ply.format == "binary_little_endian") {
    for (size_t v = 0; v < nVertices; v++) {
      std::vector<double> row;
      for (size_t k = 0; k < ply.vertexProperties.size(); k++, offset += 8) {
        row.push_back(readLittleEndian<double>(bytes, offset));
      }
      ply.vertexValues.push_back(row);
    }
    for (size_t f = 0; f < nFaces; f++) {
      size_t degree;
      if (countType == "uchar") {
        degree = readLittleEndian<uint8_t>(bytes, offset);
        offset += 1;
      } else {
        degree = readLittleEndian<uint32_t>(bytes, offset);
        offset += 4;
      }
      std::vector<size_t> face;
      for (size_t k = 0; k < degree; k++, offset += 4) face.push_back(readLittleEndian<uint32_t>(bytes, offset));
      ply.faces.push_back(face);
      std::vector<double> row;
      for (size_t k = 0; k < ply.faceProperties.size(); k++, offset += 8) {
        row.push_back(readLittleEndian<double>(bytes, offset));
      }
      ply.faceValues.push_back(row);
    }
    if (offset != bytes.size()) throw std::runtime_error("extra data after the PLY body");
  } else {
    throw std::runtime_error("unexpected PLY format " + ply.format);
  }
  return ply;
}

struct MatrixMarket {
  std::string field; // real | complex
  size_t rows = 0, cols = 0, nnz = 0;
  struct Entry {
    size_t row, col; // 0-based
    double re, im;
  };
  std::vector<Entry> entries;
};

inline MatrixMarket parseMatrixMarket(const std::string& text) {
  MatrixMarket m;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> banner = splitOn(line, ' ');
  if (banner.size() != 5 || banner[0] != "%%MatrixMarket" || banner[1] != "matrix" || banner[2] != "coordinate" ||
      banner[4] != "general") {
    throw std::runtime_error("bad Matrix Market banner: " + line);
  }
  m.field = banner[3];
  while (std::getline(in, line) && !line.empty() && line[0] == '%') {
  }
  std::istringstream size(line);
  size >> m.rows >> m.cols >> m.nnz;
  while (std::getline(in, line)) {
    std::vector<std::string> t = splitOn(line, ' ');
    MatrixMarket::Entry e{std::stoul(t[0]) - 1, std::stoul(t[1]) - 1, parseNumber(t[2]), 0.};
    if (m.field == "complex") e.im = parseNumber(t.at(3));
    if (t.size() != (m.field == "complex" ? 4u : 3u)) throw std::runtime_error("bad entry line: " + line);
    m.entries.push_back(e);
  }
  if (m.entries.size() != m.nnz) throw std::runtime_error("entry count differs from the size line");
  return m;
}

// Bitwise equality, so NaN equals NaN and every bit must survive the round trip.
inline bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0 || (a != a && b != b); }

// ---- Library values, for comparison.

// Skips the test visibly while a quantity is still a stub in the library.
#define MESHQ_CLI_COMPUTE_OR_SKIP(statement)                                                                          \
  do {                                                                                                                 \
    try {                                                                                                              \
      statement;                                                                                                       \
    } catch (const std::logic_error& e) {                                                                              \
      if (std::string(e.what()).find("not implemented") != std::string::npos) {                                       \
        GTEST_SKIP() << "skipped: the library does not compute this yet (" << e.what() << ")";                        \
      }                                                                                                                \
      throw;                                                                                                           \
    }                                                                                                                  \
  } while (false)

// Dense values of a MeshData, flattened like the tool does (Vector3 → 3 numbers, ...).
inline void appendComponents(double v, std::vector<double>& out) { out.push_back(v); }
inline void appendComponents(const geometrycentral::Vector2& v, std::vector<double>& out) {
  out.insert(out.end(), {v.x, v.y});
}
inline void appendComponents(const geometrycentral::Vector3& v, std::vector<double>& out) {
  out.insert(out.end(), {v.x, v.y, v.z});
}
inline void appendComponents(const std::array<geometrycentral::Vector3, 2>& b, std::vector<double>& out) {
  appendComponents(b[0], out);
  appendComponents(b[1], out);
}
template <typename E, typename T>
std::vector<double> flatten(const geometrycentral::MeshData<E, T>& data) {
  auto dense = data.toVector();
  std::vector<double> out;
  for (Eigen::Index i = 0; i < dense.size(); i++) appendComponents(dense[i], out);
  return out;
}

} // namespace meshq_cli_test
