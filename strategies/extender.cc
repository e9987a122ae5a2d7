#include "strategies/extender.h"

#include <fmt/format.h>

#include "framework/core/input_error.h"

namespace bboe {

void refuseThetaWithoutNonPose(const System& system, const ParamSet& params) {
  const std::string* source = params.setBy("theta");
  if (source == nullptr || system.nonPoseDim() > 0) return;
  throw InputError(*source, "theta",
                   fmt::format("does nothing for {}, whose state is all pose (theta bounds the near radius over the "
                               "other components); the parameters that apply: {}",
                               system.name(), params.names()));
}

}  // namespace bboe
