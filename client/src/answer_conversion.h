#pragma once

#include "sherlock.h"  // generated from idl/sherlock.idl
#include "sherlock/client.h"

namespace sherlock::client::internal {

/// The public form of one wire answer object.
ObjectAnswer FromWire(const sherlock_wire_AnswerObject& object);

}  // namespace sherlock::client::internal
