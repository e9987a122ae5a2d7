#pragma once
// Refuses a bundle made for another system or other model parameters: never used silently.

#include <string>

#include "framework/bundle/bundle_columns.h"
#include "systems/system.h"

namespace bboe {

// Throws InputError(source, field, ...) naming the first field that differs.
void requireBundleMatches(const BundleIdentity& identity, const System& system, const std::string& source);

}  // namespace bboe
