#pragma once
// The picture `meshq render` draws: the surface shaded with a headlight (Lambert, two-sided; faces
// seen from behind slightly darker), coloured by a scalar field, 2×2 supersampled; a title; and a
// colour bar with labelled ticks on the right. Non-finite values are drawn grey (and a grey "nan"
// swatch appears under the bar).

#include "colour_map.h"
#include "image.h"
#include "rasterizer.h"

#include <string>
#include <vector>

namespace meshq {
namespace cli {

struct PictureRequest {
  std::string title;    // drawn top left, e.g. the quantity name
  std::string subtitle; // under it, e.g. how the range was chosen
  TriangleSoup surface;
  std::vector<double> values; // per vertex (interpolated) or per polygon (flat)
  bool perVertex = true;
  ColourRange range;
  ColourMap map = ColourMap::viridis();
  std::string caption; // drawn under the subtitle when not empty, e.g. a warning about the values
  bool drawEdges = false; // polygon sides as thin dark lines
  ViewDirection view;
  int width = 800, height = 600;
};

Image renderPicture(const PictureRequest& request);

} // namespace cli
} // namespace meshq
