#include "sherlock/version.h"

#include "sherlock.h"  // generated from idl/sherlock.idl

namespace sherlock::client {

const char* Version() { return SHERLOCK_VERSION; }
int ProtocolVersion() { return sherlock_wire_kProtocolVersion; }

}  // namespace sherlock::client
