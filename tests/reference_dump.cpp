#include "reference_dump.h"

#include "test_support.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace meshq_test {

namespace {
double parseNumber(const std::string& token) {
  if (token == "nan" || token == "-nan") return std::numeric_limits<double>::quiet_NaN();
  if (token == "inf") return std::numeric_limits<double>::infinity();
  if (token == "-inf") return -std::numeric_limits<double>::infinity();
  if (token == "throws") return std::numeric_limits<double>::quiet_NaN(); // an immediate that threw here
  return std::stod(token);
}
std::vector<double> parseRow(std::istringstream& in) {
  std::vector<double> row;
  std::string token;
  while (in >> token) row.push_back(parseNumber(token));
  return row;
}
} // namespace

ReferenceDump loadReferenceDump(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot read reference dump " + path);
  ReferenceDump dump;
  std::string line;
  ReferenceQuantity* currentQuantity = nullptr;
  ReferenceMatrix* currentMatrix = nullptr;
  size_t remaining = 0;
  while (std::getline(file, line)) {
    std::istringstream in(line);
    if (remaining > 0) {
      remaining--;
      if (currentQuantity) {
        std::vector<double> row = parseRow(in);
        currentQuantity->index.push_back(static_cast<size_t>(row.at(0)));
        currentQuantity->values.emplace_back(row.begin() + 1, row.end());
      } else if (currentMatrix) {
        std::vector<double> row = parseRow(in);
        currentMatrix->entries.push_back({static_cast<size_t>(row.at(0)), static_cast<size_t>(row.at(1)), row.at(2),
                                          row.size() > 3 ? row[3] : 0.});
      }
      continue;
    }
    currentQuantity = nullptr;
    currentMatrix = nullptr;
    std::string key;
    if (!(in >> key)) continue;
    if (key == "quantity") {
      std::string name, element;
      in >> name >> element;
      if (element == "throws") {
        std::string rest;
        std::getline(in, rest);
        dump.throws[name] = rest.empty() ? rest : rest.substr(1);
        continue;
      }
      ReferenceQuantity& q = dump.quantities[name];
      q.element = element;
      in >> q.count >> q.nComponents;
      currentQuantity = &q;
      remaining = q.count;
    } else if (key == "matrix") {
      std::string name, rowsOrThrows;
      in >> name >> rowsOrThrows;
      if (rowsOrThrows == "throws") {
        std::string rest;
        std::getline(in, rest);
        dump.throws[name] = rest.empty() ? rest : rest.substr(1);
        continue;
      }
      ReferenceMatrix& m = dump.matrices[name];
      std::string kind;
      m.rows = std::stoul(rowsOrThrows);
      in >> m.cols >> m.nnz >> kind;
      m.complex = kind == "complex";
      currentMatrix = &m;
      remaining = m.nnz;
    } else if (key == "scalar") {
      std::string name, value;
      in >> name >> value;
      if (value == "throws") {
        std::string rest;
        std::getline(in, rest);
        dump.throws[name] = rest.empty() ? rest : rest.substr(1);
      } else {
        dump.scalars[name] = parseNumber(value);
      }
    } else if (key == "summary" || key == "summary_matrix") {
      std::string name, field;
      in >> name;
      ReferenceSummary& s = dump.summaries[name];
      while (in >> field) s.fields.push_back(field);
    } else if (key == "load") {
      std::getline(in, dump.loadError);
    } else if (key == "h" || key == "v" || key == "e" || key == "f" || key == "bl" || key == "vout" || key == "vflags" ||
               key == "eflags") {
      dump.records[key].push_back(parseRow(in));
    } else {
      std::string rest;
      std::getline(in, rest);
      dump.header[key] = rest.empty() ? rest : rest.substr(1);
    }
  }
  return dump;
}

std::string referenceDumpPath(const std::string& meshFile, const std::string& mode, const std::string& kind) {
  std::string stem = meshFile.substr(0, meshFile.find_last_of('.'));
  return testDataPath("reference/" + stem + "." + mode + "." + kind + ".txt");
}

} // namespace meshq_test
