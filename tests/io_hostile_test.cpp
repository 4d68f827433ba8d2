// Hostile and unusual inputs for every reader: endless devices and streams (/dev/zero, random
// bytes, text that never becomes a mesh), files of zeros, records that spill over their line,
// binary-looking "solid" STL files, message grammar, and the valid OBJ forms exporters write
// (a UTF-8 byte-order mark, backslash line continuations).

#include "io_test_helpers.h"
#include "test_support.h"

#include "geometrycentral/surface/meshio.h"
#include "geometrycentral/utilities/parallel.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fcntl.h>
#include <istream>
#include <streambuf>
#include <sys/stat.h>
#include <thread>

using namespace meshq_io_test;
using geometrycentral::surface::readSurfaceMesh;
using meshq_test::errorOf;

namespace {

const char* const kTypes[] = {"obj", "ply", "off", "stl"};

// An endless stream: byte i is next(i). Counts what was read, so tests can check that reading
// stopped early.
class EndlessBuf : public std::streambuf {
public:
  explicit EndlessBuf(std::string prefix, char (*next)(size_t)) : prefix_(std::move(prefix)), next_(next) {}
  size_t produced() const { return produced_; }

protected:
  int_type underflow() override {
    for (size_t i = 0; i < sizeof(block_); i++, produced_++) {
      block_[i] = produced_ < prefix_.size() ? prefix_[produced_] : next_(produced_ - prefix_.size());
    }
    setg(block_, block_, block_ + sizeof(block_));
    return traits_type::to_int_type(block_[0]);
  }

private:
  std::string prefix_;
  char (*next_)(size_t);
  char block_[1 << 14];
  size_t produced_ = 0;
};

char zeroByte(size_t) { return '\0'; }
char randomByte(size_t i) { // a fixed pseudo-random sequence (splitmix64 of the position)
  uint64_t z = uint64_t(i) + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return char((z ^ (z >> 31)) & 0xFF);
}
char yesByte(size_t i) { return i % 2 == 0 ? 'y' : '\n'; }          // `yes`
char noNewlineByte(size_t) { return '7'; }                              // one endless line of digits

// The error of reading an endless stream as `type`, and how much of it was read.
std::string endlessStreamError(const std::string& prefix, char (*next)(size_t), const std::string& type,
                               size_t& produced) {
  EndlessBuf buf(prefix, next);
  std::istream in(&buf);
  std::string message;
  try {
    readSurfaceMesh(in, type);
    ADD_FAILURE() << "no error for an endless " << type << " stream";
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  produced = buf.produced();
  return message;
}

} // namespace

// A file of 10 MB of zeros: each reader stops at its first line or header with its usual message.
TEST(IoHostile, TenMegabytesOfZerosFailAtTheStart) {
  TempDir dir;
  const std::string zeros(10 << 20, '\0');
  const struct {
    const char* type;
    const char* expected;
  } cases[] = {{"obj", "line 1: unknown OBJ record '\\x00\\x00"},
               {"ply", "line 1: not a PLY file"},
               {"off", "line 1: not an OFF file"},
               {"stl", "not ASCII STL (no leading 'solid') and not a valid binary STL: the header declares 0 "
                       "triangles"}};
  for (const auto& c : cases) {
    const std::string path = dir.write(std::string("zeros.") + c.type, zeros);
    const std::string message = errorOf([&] { readSurfaceMesh(path); });
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
    EXPECT_EQ(message.find("reading stopped"), std::string::npos) << message; // a regular file is read whole
  }
}

// The real /dev/zero (a character device, no size): reading stops in the first block instead of
// filling memory, and the message says where and why.
TEST(IoHostile, DevZeroStopsAtOnce) {
  if (!std::filesystem::exists("/dev/zero")) GTEST_SKIP() << "skipped: no /dev/zero";
  for (const char* type : kTypes) {
    const auto start = std::chrono::steady_clock::now();
    const std::string message = errorOf([&] { readSurfaceMesh("/dev/zero", type); });
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_LT(seconds, 2.) << type; // it took 8 s and 2.1 GB before failing with bad_alloc
    EXPECT_NE(message.find("/dev/zero"), std::string::npos) << message;
    EXPECT_NE(message.find("reading stopped after"), std::string::npos) << message;
  }
  EXPECT_NE(errorOf([&] { readSurfaceMesh("/dev/zero", "obj"); })
                .find("/dev/zero, line 1: unknown OBJ record '\\x00' (reading stopped after 1 byte of an input of "
                      "unknown size: line 1 holds a NUL byte (byte offset 0), which no text mesh file holds)"),
            std::string::npos);
}

// Endless streams of zeros, random bytes, `yes` output and one endless line: every reader stops
// after a bounded amount, with its usual message for the first bad line or header.
TEST(IoHostile, EndlessStreamsStopEarly) {
  struct Source {
    const char* name;
    char (*next)(size_t);
  } sources[] = {{"zeros", zeroByte}, {"random", randomByte}, {"yes", yesByte}, {"one line", noNewlineByte}};
  for (const Source& s : sources) {
    for (const char* type : kTypes) {
      size_t produced = 0;
      const std::string message = endlessStreamError("", s.next, type, produced);
      EXPECT_NE(message.find("<stream>"), std::string::npos) << s.name << " " << type << ": " << message;
      EXPECT_NE(message.find("reading stopped"), std::string::npos) << s.name << " " << type << ": " << message;
      // One endless line is cut at 64 MiB; everything else within the first blocks.
      const size_t bound = s.next == noNewlineByte ? (size_t(65) << 20) * 2 : size_t(1) << 20;
      EXPECT_LT(produced, bound) << s.name << " " << type;
    }
  }
  size_t produced = 0;
  EXPECT_NE(endlessStreamError("", yesByte, "obj", produced).find("line 1: unknown OBJ record 'y'"), std::string::npos);
  EXPECT_NE(endlessStreamError("", yesByte, "ply", produced).find("line 1: not a PLY file"), std::string::npos);
  EXPECT_NE(endlessStreamError("", yesByte, "off", produced).find("line 1: not an OFF file"), std::string::npos);
}

// A valid start followed by an endless tail: the reader stops at the first line that cannot
// belong to the file (text) or at the size the header allows (binary).
TEST(IoHostile, ValidStartThenEndlessGarbage) {
  size_t produced = 0;
  std::string m = endlessStreamError("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", yesByte, "obj", produced);
  EXPECT_NE(m.find("<stream>, line 5: unknown OBJ record 'y'"), std::string::npos) << m;
  m = endlessStreamError("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", yesByte, "off", produced);
  EXPECT_NE(m.find("line 7: unexpected data 'y' after the last face"), std::string::npos) << m;
  // Binary PLY: 3 float vertices and one uchar/int face take at most 36 + 1 + 255 * 4 bytes.
  const std::string header = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 1\n"
                             "property list uchar int vertex_indices\nend_header\n";
  m = endlessStreamError(header, zeroByte, "ply", produced);
  EXPECT_NE(m.find("face with 0 vertices"), std::string::npos) << m;
  EXPECT_NE(m.find("reading stopped after " + std::to_string(header.size() + 36 + 1 + 1020 + 1) + " bytes"),
            std::string::npos)
      << m;
  EXPECT_LT(produced, size_t(1) << 20);
  // Binary STL of random triangles: stops at the first non-finite coordinate, long before the
  // size its (random) count claims.
  m = endlessStreamError("", randomByte, "stl", produced);
  EXPECT_LT(produced, size_t(1) << 20) << m;
}

// A named pipe: valid meshes of every format come through whole (the guard accepts them), and
// /dev/zero-like content is stopped.
TEST(IoHostile, NamedPipeReadsValidMeshes) {
  TempDir dir;
  SimplePolygonMesh mesh;
  mesh.vertexCoordinates = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  mesh.polygons = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const char* type : kTypes) {
    const std::string content = writeToString(mesh, type);
    const std::string fifo = dir.file(std::string("pipe.") + type);
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::thread writer([&] {
      std::FILE* f = std::fopen(fifo.c_str(), "wb");
      if (f == nullptr) return;
      std::fwrite(content.data(), 1, content.size(), f);
      std::fclose(f);
    });
    SimplePolygonMesh read;
    std::string message = errorOf([&] { read.readMeshFromFile(fifo); });
    writer.join();
    EXPECT_EQ(message, "") << type;
    EXPECT_EQ(read.nFaces(), 4u) << type;
    EXPECT_EQ(read.nVertices(), std::string(type) == "stl" ? 12u : 4u) << type;
  }
}

// An ASCII PLY record is one line: an extra or missing value is reported on its own line.
TEST(IoHostile, AsciiPlyRecordsAreLines) {
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  EXPECT_NE(parseError(head + "0 0 0\n1 0 0 7\n0 1 0\n3 0 1 2\n", "ply")
                .find("line 11: element 'vertex' record 1 of 3: unexpected '7' after the record's last value "
                      "(3 properties declared; each record is one line)"),
            std::string::npos);
  EXPECT_NE(parseError(head + "0 0 0\n1 0\n0 1 0\n3 0 1 2\n", "ply")
                .find("line 11: element 'vertex' record 1 of 3: the line ends before the record's last value"),
            std::string::npos);
  EXPECT_NE(parseError(head + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "ply")
                .find("line 13: element 'face' record 0 of 1: the line ends before the record's last value"),
            std::string::npos);
  // Blank lines between records are still fine, and CRLF too.
  EXPECT_EQ(parse(head + "0 0 0\r\n\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n", "ply").nFaces(), 1u);
  // Through a stream, with an indented end_header (the guard finds the header's end as the parser).
  std::string indented = head;
  indented.replace(indented.find("end_header"), 10, "  end_header");
  std::istringstream in(indented + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(errorOf([&] { readSurfaceMesh(in, "ply"); }), "");
}

// A "solid" header with the size of a binary STL (but another count): the ASCII error is kept
// and the likely real problem named.
TEST(IoHostile, SolidHeaderWithBinarySizeNamesTheCount) {
  std::string stl(84 + 50 * 2, '\0');
  std::memcpy(&stl[0], "solid exported", 14);
  stl[80] = 5; // says 5 triangles, holds 2
  const std::string message = parseError(stl, "stl");
  EXPECT_NE(message.find("line 1: "), std::string::npos) << message;
  EXPECT_NE(message.find("its size, 184 bytes, is that of a binary STL of 2 triangles: if it is binary, the "
                         "triangle count at byte offset 80, 5, is wrong"),
            std::string::npos)
      << message;
  // A text file that is simply broken gets no such note.
  EXPECT_EQ(parseError("solid x\nfacet normal 0 0 1\n", "stl").find("binary"), std::string::npos);
}

// Counts in messages agree with their nouns.
TEST(IoHostile, MessagesUseSingularForOne) {
  EXPECT_NE(parseError("v 0 0 0\nf 1\n", "obj").find("line 2: face with 1 vertex (at least 3 are needed)"),
            std::string::npos);
  EXPECT_NE(parseError("v 0 0 0\nf 1 2 3\n", "obj").find("vertex index 2 is out of range (the file has 1 vertex)"),
            std::string::npos);
  EXPECT_NE(parseError("v 0 0 0\nvt 0 0\nf 1/1 1/2 1/1\n", "obj")
                .find("texture coordinate index 2 is out of range (the file has 1 texture coordinate)"),
            std::string::npos);
  EXPECT_NE(parseError("v 0 0 0\nf 1 -2 1\n", "obj").find("(only 1 vertex read so far)"), std::string::npos);
  EXPECT_NE(parseError("OFF\n1 1 0\n0 0 0\n1 0\n", "off").find("face with 1 vertex"), std::string::npos);
  EXPECT_NE(parseError("OFF\n1 1 0\n0 0 0\n3 0 0 4\n", "off").find("(the file has 1 vertex;"), std::string::npos);
  EXPECT_NE(parseError("OFF\n1 1 0\n", "off").find("0 of 1 vertex read"), std::string::npos);
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  EXPECT_NE(parseError(head + "0 0 0\n1 0\n", "ply").find("face with 1 vertex (at least"), std::string::npos);
  EXPECT_NE(parseError(head + "0 0 0\n3 0 0 1\n", "ply").find("(the file has 1 vertex)"), std::string::npos);
}

// A UTF-8 byte-order mark before OBJ, OFF and ASCII STL text is skipped; lines keep their numbers.
TEST(IoHostile, ByteOrderMarkIsSkipped) {
  const std::string bom = "\xEF\xBB\xBF";
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  expectSameMesh(parse(obj, "obj"), parse(bom + obj, "obj"));
  const std::string off = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  expectSameMesh(parse(off, "off"), parse(bom + off, "off"));
  const std::string stl = "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                          "endloop\nendfacet\nendsolid t\n";
  expectSameMesh(parse(stl, "stl"), parse(bom + stl, "stl"));
  EXPECT_NE(parseError(bom + "v 0 0 0\nq\n", "obj").find("line 2: unknown OBJ record 'q'"), std::string::npos);
  // Through a stream too (the guard sees the mark before the first keyword).
  std::istringstream in(bom + obj);
  EXPECT_EQ(errorOf([&] { readSurfaceMesh(in, "obj"); }), "");
}

// OBJ line continuation: a record's line ending in '\' goes on on the next line; comment lines
// are not continued; errors name physical lines.
TEST(IoHostile, ObjBackslashContinuesARecord) {
  const std::string plain = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 4 3\n";
  expectSameMesh(parse(plain, "obj"), parse("v 0 0 0\nv 1 0 \\\n 0\nv 0 1 0\nv 1 1 0\nf 1 2 \\\n4 3\n", "obj"));
  expectSameMesh(parse(plain, "obj"),
                 parse("v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nv 1 1 0\r\nf 1 2\\\r\n4\\\r\n3\r\n", "obj"));
  expectSameMesh(parse(plain, "obj"), parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n  \\\nf 1 2 4 3\n", "obj"));
  expectSameMesh(parse(plain, "obj"), parse("v\\\n0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf\\\n1 2 4 3\n", "obj"));
  // A comment ending in a backslash (a Windows path) does not swallow the next record.
  expectSameMesh(parse(plain, "obj"),
                 parse("# from C:\\models\\\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 4 3\n", "obj"));
  EXPECT_NE(parseError("v 0 0 0\nv 1 0 0\nv 0 1 \\\n0\nf 1 2 \\\n 9\n", "obj")
                .find("line 6: vertex index 9 is out of range"),
            std::string::npos);
  EXPECT_NE(parseError("v 0 0 0\\\nq\n", "obj").find("line 2: invalid vertex value"), std::string::npos);
  // Through a stream (the guard of inputs of unknown size reads continued records too).
  std::istringstream in("v\\\n0 0 0\nv 1 0 0\nv 0 1 \\\r\n0\nf 1 \\\n2 3\n");
  EXPECT_EQ(errorOf([&] { readSurfaceMesh(in, "obj"); }), "");
  // A backslash that does not end the line is no continuation.
  EXPECT_NE(parseError("v 0 0 0\\x\n", "obj").find("line 1: invalid z coordinate '0\\x'"), std::string::npos);
}

// Continued lines across the parallel reader's chunks: the same mesh as without continuations,
// for any thread count.
TEST(IoHostile, ObjContinuationsAcrossChunksMatchThePlainFile) {
  std::string plain, continued;
  const int n = 200;
  for (int i = 0; i <= n; i++) {
    for (int j = 0; j <= n; j++) {
      const std::string x = std::to_string(i), y = std::to_string(j);
      plain += "v " + x + " " + y + " 0.5\n";
      continued += "v " + x + " \\\n" + y + " \\\n 0.5\n";
    }
  }
  for (int i = 0; i < n; i++) {
    for (int j = 0; j < n; j++) {
      const int a = i * (n + 1) + j + 1;
      const std::string f = std::to_string(a) + " " + std::to_string(a + n + 1) + " " + std::to_string(a + n + 2) +
                            " " + std::to_string(a + 1);
      plain += "f " + f + "\n";
      continued += "f \\\n" + f + " \\\r\n\n";
    }
  }
  ASSERT_GT(continued.size(), size_t(1) << 20); // several chunks
  const SimplePolygonMesh expected = parse(plain, "obj");
  for (int threads : {1, 2, 3}) {
    geometrycentral::setNumThreads(threads);
    expectSameMesh(expected, parse(continued, "obj"));
  }
  geometrycentral::setNumThreads(0);
}
