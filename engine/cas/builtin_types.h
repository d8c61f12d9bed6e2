#pragma once

namespace sherlock {

class TypeSystem;

/// Registers the engine's annotation types (annotations.h) and views (views.h).
void RegisterBuiltinTypes(TypeSystem& types);

}  // namespace sherlock
