#pragma once

#include "engine/annotator/registry.h"

namespace sherlock {

/// Registers the annotator FaultInjection, for tests of supervision only: sherlockd adds it to
/// its registry with --enable-test-faults and never otherwise. Each frame it looks for a trigger
/// file (parameter `trigger`); when the file exists it is removed and the annotator does what
/// `mode` says: "segfault" (a real SIGSEGV), "hang" (loops forever without looking at its stop
/// token), or "overrun" (sleeps `overrun_ms` ignoring the stop token, then returns).
void RegisterFaultInjection(Registry& registry);

}  // namespace sherlock
