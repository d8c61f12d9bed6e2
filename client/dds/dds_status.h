#pragma once

#include <dds/dds.h>

#include <string_view>

#include "engine/base/status.h"

namespace sherlock::dds {

/// The one place a Cyclone return code becomes a Status: ok for rc >= 0, else the code's
/// dds_strretcode text after `what` ("create participant: Precondition not met").
Status FromDds(dds_return_t rc, std::string_view what);

}  // namespace sherlock::dds
