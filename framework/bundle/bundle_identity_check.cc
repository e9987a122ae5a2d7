#include "framework/bundle/bundle_identity_check.h"

#include <fmt/core.h>

#include "framework/core/input_error.h"

namespace bboe {

void requireBundleMatches(const BundleIdentity& identity, const System& system, const std::string& source) {
  if (identity.system_name != system.name()) {
    throw InputError(source, "system",
                     fmt::format("bundle is for '{}', not '{}'", identity.system_name, system.name()));
  }
  if (identity.parameter_hash != system.parameterHash()) {
    throw InputError(source, "parameter_hash",
                     fmt::format("bundle was made for other '{}' model parameters (hash {:016x}, model {:016x})",
                                 system.name(), identity.parameter_hash, system.parameterHash()));
  }
  if (identity.dt != system.dt()) {
    throw InputError(source, "dt", fmt::format("bundle dt {} differs from the model's {}", identity.dt, system.dt()));
  }
  if (identity.state_dim != system.stateDim() || identity.control_dim != system.controlDim()) {
    throw InputError(source, "dimensions",
                     fmt::format("bundle has state/control dimensions {}/{}, the model {}/{}", identity.state_dim,
                                 identity.control_dim, system.stateDim(), system.controlDim()));
  }
}

}  // namespace bboe
