#include "client/dds/participant.h"

#include <cstdlib>
#include <fstream>
#include <map>
#include <mutex>

#include "client/dds/dds_status.h"

namespace sherlock::dds {

std::string LoopbackConfigXml(const std::string& extra) {
  return "<CycloneDDS><Domain id=\"any\">"
         "<General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"
         "<AllowMulticast>false</AllowMulticast></General>"
         "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
         "<MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>"
         "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"
         "<Internal><NackDelay>1ms</NackDelay><PreEmptiveAckDelay>1ms</PreEmptiveAckDelay>"
         "<HeartbeatInterval min=\"1ms\" minsched=\"5ms\">20ms</HeartbeatInterval></Internal>" +
         extra + "</Domain></CycloneDDS>";
}

std::string LargeSampleConfigXml() {
  return LoopbackConfigXml(
      "<General><MaxMessageSize>65000B</MaxMessageSize><FragmentSize>64000B</FragmentSize>"
      "</General><Internal><SocketReceiveBufferSize min=\"4MB\"/></Internal>");
}

namespace {

// $SHERLOCK_DDS_CONFIG names a Cyclone XML file used when the caller gives no XML: how a
// container or a host off loopback configures every process (config/dds/, docker/README.md)
// without a flag in each program. Cyclone expands ${VAR} inside it.
Result<std::string> DefaultConfigXml() {
  const char* path = std::getenv("SHERLOCK_DDS_CONFIG");
  if (path == nullptr || *path == '\0') return LoopbackConfigXml();
  if (!std::ifstream(path).good()) {
    return NotFound(std::string("SHERLOCK_DDS_CONFIG: cannot open DDS config file '") + path + "'");
  }
  return "file://" + std::string(path);
}

}  // namespace

Result<Entity> CreateParticipant(uint32_t domain_id, const std::string& config_xml) {
  // A domain is configured once per process; its handle lives as long as the process so that
  // participants made later share it.
  static std::mutex mu;
  static std::map<uint32_t, dds_entity_t>* domains = new std::map<uint32_t, dds_entity_t>();
  {
    std::lock_guard lock(mu);
    if (domains->count(domain_id) == 0) {
      std::string xml = config_xml;
      if (xml.empty()) {
        SHERLOCK_ASSIGN_OR_RETURN(xml, DefaultConfigXml());
      }
      const dds_entity_t domain = dds_create_domain(domain_id, xml.c_str());
      if (domain < 0 && domain != DDS_RETCODE_PRECONDITION_NOT_MET) {
        return FromDds(domain, "configure DDS domain " + std::to_string(domain_id));
      }
      (*domains)[domain_id] = domain;  // PRECONDITION_NOT_MET: made elsewhere, use as it is
    }
  }
  const dds_entity_t participant = dds_create_participant(domain_id, nullptr, nullptr);
  if (participant < 0) {
    return FromDds(participant, "create DDS participant on domain " + std::to_string(domain_id));
  }
  // At exit, stop DDS before OpenSSL's own exit handler frees its locks: with DDS Security on,
  // Cyclone's threads otherwise encrypt a last heartbeat with a freed OpenSSL (a SIGSEGV in 1
  // of 4 CLI runs, found by tests/deploy/security_test). atexit handlers run last-registered
  // first, and OpenSSL registered its handler while the first participant loaded the plugins.
  static std::once_flag at_exit;
  std::call_once(at_exit, [] { std::atexit([] { dds_delete(DDS_CYCLONEDDS_HANDLE); }); });
  return Entity(participant);
}

uint32_t DomainFromEnvironment(uint32_t fallback) {
  const char* text = std::getenv("SHERLOCK_DDS_DOMAIN");
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  const unsigned long v = std::strtoul(text, &end, 10);
  return (*end == '\0' && v < 230) ? static_cast<uint32_t>(v) : fallback;
}

}  // namespace sherlock::dds
