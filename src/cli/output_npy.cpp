// .npy: one quantity as a NumPy array (format version 1.0: the magic "\x93NUMPY", version bytes,
// a little-endian uint16 header length, an ASCII dict padded with spaces and ended by '\n' so the
// data starts at a multiple of 64 bytes, then the data). dtype '<f8' (little-endian float64), C
// order; shape (n,) for a number per element, (n, 2) / (n, 3) for Vector2 / Vector3, (n, 2, 3)
// for a tangent basis (X, Y), () for a single number. np.load reads it.

#include "output_formats.h"

#include "geometrycentral/surface/io_writers.h"

namespace meshq {
namespace cli {

namespace io = geometrycentral::surface::io;

namespace {

void checkNpy(const std::vector<const QuantityInfo*>& quantities) {
  requireOneQuantity(quantities, ".npy");
  requireNoMatrices(quantities, ".npy");
}

// "(n, 3)", "(n,)", "()".
std::string shapeTuple(const QuantityInfo& info, size_t nElements) {
  std::vector<size_t> shape;
  if (info.element != ElementKind::Scalar) shape.push_back(nElements);
  for (size_t extent : valueShape(info.valueType)) shape.push_back(extent);
  std::string text = "(";
  for (size_t i = 0; i < shape.size(); i++) text += (i ? ", " : "") + std::to_string(shape[i]);
  return text + (shape.size() == 1 ? ",)" : ")");
}

void writeNpy(const ExportInput& input, std::ostream& stream) {
  const QuantityInfo& info = *input.quantities.front();
  const QuantityValues values = input.compute(info);
  std::string header =
      "{'descr': '<f8', 'fortran_order': False, 'shape': " + shapeTuple(info, values.nElements) + ", }";
  const size_t preamble = 10; // magic (6) + version (2) + header length (2)
  size_t padded = (preamble + header.size() + 1 + 63) / 64 * 64;
  header.append(padded - preamble - header.size() - 1, ' ');
  header.push_back('\n');

  input.timer.run("write " + input.outputPath, [&]() {
    io::OutputBuffer out(stream);
    out.putBytes("\x93NUMPY\x01\x00", 8);
    out.putLittleEndian(uint16_t(header.size()));
    out.put(header);
    for (double x : values.values) out.putLittleEndian(x);
    out.finish();
  });
}

} // namespace

OutputFormat npyOutputFormat() { return {".npy", "one quantity as a NumPy float64 array", checkNpy, writeNpy}; }

} // namespace cli
} // namespace meshq
