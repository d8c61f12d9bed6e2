#pragma once

#include "engine/annotator/registry.h"

namespace sherlock {

/// Registers every annotator in annotators/ with `registry`.
void RegisterBuiltinAnnotators(Registry& registry);

/// A registry with every built-in annotator, made once.
const Registry& BuiltinRegistry();

}  // namespace sherlock
