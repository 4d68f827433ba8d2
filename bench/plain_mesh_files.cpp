#include "plain_mesh_files.h"

#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace bench {

std::string readWholeFile(const std::string& path) {
  std::unique_ptr<FILE, int (*)(FILE*)> file(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!file) throw std::runtime_error("cannot open " + path);
  std::fseek(file.get(), 0, SEEK_END);
  long size = std::ftell(file.get());
  std::fseek(file.get(), 0, SEEK_SET);
  std::string bytes(static_cast<size_t>(size), '\0');
  if (std::fread(bytes.data(), 1, bytes.size(), file.get()) != bytes.size()) throw std::runtime_error("cannot read " + path);
  return bytes;
}

namespace {

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

const char* skipBlanks(const char* p, const char* end) {
  while (p < end && isBlank(*p)) p++;
  return p;
}

const char* skipLine(const char* p, const char* end) {
  const void* newline = std::memchr(p, '\n', static_cast<size_t>(end - p));
  return newline ? static_cast<const char*>(newline) + 1 : end;
}

// Size of a PLY scalar type (both naming schemes).
size_t plyScalarBytes(const std::string& type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "double" || type == "float64") return 8;
  return 4;
}

} // namespace

PlainSoup parseObjPlain(const std::string& path) {
  const std::string bytes = readWholeFile(path);
  const char* p = bytes.data();
  const char* end = p + bytes.size();
  PlainSoup soup;
  while (p < end) {
    if (end - p > 2 && p[0] == 'v' && p[1] == ' ') {
      p += 2;
      for (int k = 0; k < 3; k++) {
        p = skipBlanks(p, end);
        double value;
        auto [next, error] = std::from_chars(p, end, value);
        if (error != std::errc()) throw std::runtime_error(path + ": bad vertex coordinate");
        soup.xyz.push_back(value);
        p = next;
      }
    } else if (end - p > 2 && p[0] == 'f' && p[1] == ' ') {
      p += 2;
      int nVertices = static_cast<int>(soup.nVertices());
      while (true) {
        p = skipBlanks(p, end);
        if (p == end || *p == '\n') break;
        long index;
        auto [next, error] = std::from_chars(p, end, index);
        if (error != std::errc()) throw std::runtime_error(path + ": bad face index");
        soup.faceVertex.push_back(static_cast<int>(index > 0 ? index - 1 : nVertices + index));
        p = next;
        while (p < end && !isBlank(*p) && *p != '\n') p++; // the /t/n part of the token
      }
      soup.faceStart.push_back(static_cast<int>(soup.faceVertex.size()));
    }
    p = skipLine(p, end);
  }
  return soup;
}

PlainSoup readBinaryPlyPlain(const std::string& path) {
  const std::string bytes = readWholeFile(path);
  size_t headerEnd = bytes.find("end_header\n");
  if (bytes.compare(0, 4, "ply\n") != 0 || headerEnd == std::string::npos) throw std::runtime_error(path + ": not a PLY file");
  std::istringstream header(bytes.substr(0, headerEnd));
  size_t nVertices = 0, nFaces = 0, vertexPropertyBytes = 0, coordinateBytes = 0;
  std::string line, element;
  while (std::getline(header, line)) {
    std::istringstream words(line);
    std::string keyword, type;
    words >> keyword;
    if (keyword == "format" && line != "format binary_little_endian 1.0") throw std::runtime_error(path + ": not binary little-endian");
    if (keyword == "element") {
      size_t count = 0;
      words >> element >> count;
      if (element == "vertex") nVertices = count;
      if (element == "face") nFaces = count;
    } else if (keyword == "property" && element == "vertex") {
      words >> type;
      size_t size = plyScalarBytes(type);
      if (coordinateBytes == 0) coordinateBytes = size;
      vertexPropertyBytes += size;
    } else if (keyword == "property" && element == "face" && line != "property list uchar int vertex_indices") {
      throw std::runtime_error(path + ": unsupported face property '" + line + "'");
    }
  }
  const char* p = bytes.data() + headerEnd + std::strlen("end_header\n");
  const char* end = bytes.data() + bytes.size();
  if (static_cast<size_t>(end - p) < nVertices * vertexPropertyBytes) throw std::runtime_error(path + ": truncated");

  PlainSoup soup;
  soup.xyz.resize(3 * nVertices);
  for (size_t v = 0; v < nVertices; v++, p += vertexPropertyBytes) {
    for (int k = 0; k < 3; k++) {
      if (coordinateBytes == 8) {
        std::memcpy(&soup.xyz[3 * v + k], p + 8 * k, 8);
      } else {
        float value;
        std::memcpy(&value, p + 4 * k, 4);
        soup.xyz[3 * v + k] = value;
      }
    }
  }
  soup.faceStart.reserve(nFaces + 1);
  soup.faceVertex.reserve(3 * nFaces);
  for (size_t f = 0; f < nFaces; f++) {
    if (p >= end) throw std::runtime_error(path + ": truncated");
    size_t degree = static_cast<unsigned char>(*p++);
    if (static_cast<size_t>(end - p) < 4 * degree) throw std::runtime_error(path + ": truncated");
    size_t start = soup.faceVertex.size();
    soup.faceVertex.resize(start + degree);
    std::memcpy(&soup.faceVertex[start], p, 4 * degree);
    p += 4 * degree;
    soup.faceStart.push_back(static_cast<int>(soup.faceVertex.size()));
  }
  return soup;
}

void dropUnreferencedVertices(PlainSoup& soup) {
  std::vector<int> newIndex(soup.nVertices(), -1);
  for (int v : soup.faceVertex) newIndex[v] = 0;
  int next = 0;
  for (size_t v = 0; v < newIndex.size(); v++) {
    if (newIndex[v] < 0) continue;
    for (int k = 0; k < 3; k++) soup.xyz[3 * next + k] = soup.xyz[3 * v + k];
    newIndex[v] = next++;
  }
  soup.xyz.resize(3 * static_cast<size_t>(next));
  for (int& v : soup.faceVertex) v = newIndex[v];
}

} // namespace bench
