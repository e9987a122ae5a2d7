#pragma once
// dynobench's box obstacle (centre and size) as a polygon. The reader and the writer share this
// arithmetic, so the writer can tell whether a rectangle reads back exactly as a box.

#include "framework/geometry/polygon.h"

namespace bboe {

// Counter-clockwise from the lower-left corner.
inline Polygon boxPolygon(double center_x, double center_y, double size_x, double size_y) {
  const double hx = 0.5 * size_x;
  const double hy = 0.5 * size_y;
  return Polygon{{{center_x - hx, center_y - hy},
                  {center_x + hx, center_y - hy},
                  {center_x + hx, center_y + hy},
                  {center_x - hx, center_y + hy}}};
}

}  // namespace bboe
