#pragma once
// Reader for the reference-value dumps in tests/data/reference (format: README.md there).
// A dump holds, for one mesh read in one mode, the counts, the connectivity (full dumps), every
// quantity per element, every sparse matrix entry, scalars, and which quantities threw; summary
// dumps hold per-quantity statistics instead of values.

#include <map>
#include <string>
#include <vector>

namespace meshq_test {

struct ReferenceQuantity {
  std::string element; // vertex, halfedge, corner, edge, face
  size_t count = 0, nComponents = 0;
  std::vector<size_t> index;                // first column of each row (dense or raw index)
  std::vector<std::vector<double>> values;  // one row per element
};

struct ReferenceMatrix {
  size_t rows = 0, cols = 0, nnz = 0;
  bool complex = false;
  struct Entry {
    size_t row, col;
    double re, im;
  };
  std::vector<Entry> entries; // column-major order of the compressed matrix
};

// summary <name> <n> <ncomp> <sum> <sumAbs> <sumIndexWeighted> <min> <max> <nNaN>, and
// summary_matrix <name> <rows> <cols> <nnz> <real|complex> <sum> <sumAbs> <sumIndexWeighted> <min> <max> <nNaN> ...
struct ReferenceSummary {
  std::vector<std::string> fields; // everything after the name, as text
};

struct ReferenceDump {
  std::map<std::string, std::string> header;              // "nVertices" -> "4", "mode" -> "manifold", ...
  std::map<std::string, std::vector<std::vector<double>>> records; // "h", "v", "e", "f", "bl", "vout", "vflags", "eflags"
  std::map<std::string, ReferenceQuantity> quantities;
  std::map<std::string, ReferenceMatrix> matrices;
  std::map<std::string, double> scalars;
  std::map<std::string, std::string> throws;              // quantity -> message
  std::map<std::string, ReferenceSummary> summaries;
  std::string loadError;                                  // "load throws <message>", if any

  bool has(const std::string& headerKey) const { return header.count(headerKey) > 0; }
  long long count(const std::string& headerKey) const { return std::stoll(header.at(headerKey)); }
};

// Throws std::runtime_error if the file cannot be read.
ReferenceDump loadReferenceDump(const std::string& path);

// Path of tests/data/reference/<mesh>.<mode>.<kind>.txt (kind: full or summary).
std::string referenceDumpPath(const std::string& meshFile, const std::string& mode, const std::string& kind);

} // namespace meshq_test
