#pragma once

#include <cstdint>
#include <string>

#include "client/dds/entity.h"
#include "engine/base/result.h"

namespace sherlock::dds {

/// Cyclone XML that pins DDS to loopback with unicast discovery and the fast timers measured in
/// DDS-NOTES.md. `extra` is inserted inside <Domain> (e.g. large-message settings).
std::string LoopbackConfigXml(const std::string& extra = "");

/// Settings for VGA RGB-D frames at 30 Hz (DDS-NOTES.md: fragment and socket buffer sizes).
std::string LargeSampleConfigXml();

/// Creates a participant on `domain_id`. The first call for a domain in this process configures
/// it with `config_xml` (empty: the file $SHERLOCK_DDS_CONFIG names, else LoopbackConfigXml());
/// later calls share that configuration.
Result<Entity> CreateParticipant(uint32_t domain_id, const std::string& config_xml = "");

/// The domain id from $SHERLOCK_DDS_DOMAIN, else `fallback`.
uint32_t DomainFromEnvironment(uint32_t fallback = 0);

}  // namespace sherlock::dds
