#pragma once
// A rigid rectangular body, read from a dynobench `size: [length, width]` key.

#include <cmath>
#include <string>
#include <vector>

#include "systems/model_reader.h"

namespace bboe {

struct BoxBody {
  double length = 0.0;  // along the body's yaw
  double width = 0.0;

  static BoxBody read(const ModelReader& model, const std::string& key) {
    const std::vector<double> size = model.numbers(key, 2, NumberRange::kPositive);
    return {size[0], size[1]};
  }
  // Distance from the box's centre to a corner.
  double halfDiagonal() const { return 0.5 * std::hypot(length, width); }
};

}  // namespace bboe
