#include "client/dds/dds_status.h"

#include <string>

namespace sherlock::dds {

Status FromDds(dds_return_t rc, std::string_view what) {
  if (rc >= 0) return Status::Ok();
  std::string m(what);
  m += ": ";
  m += dds_strretcode(rc);
  switch (rc) {
    case DDS_RETCODE_TIMEOUT:
      return DeadlineExceeded(std::move(m));
    case DDS_RETCODE_BAD_PARAMETER:
      return InvalidArgument(std::move(m));
    case DDS_RETCODE_PRECONDITION_NOT_MET:
    case DDS_RETCODE_NOT_ENABLED:
    case DDS_RETCODE_ILLEGAL_OPERATION:
      return FailedPrecondition(std::move(m));
    case DDS_RETCODE_OUT_OF_RESOURCES:
      return ResourceExhausted(std::move(m));
    case DDS_RETCODE_NOT_ALLOWED_BY_SECURITY:
      return PermissionDenied(std::move(m));
    case DDS_RETCODE_ALREADY_DELETED:
      return NotFound(std::move(m));
    case DDS_RETCODE_UNSUPPORTED:
      return Unimplemented(std::move(m));
    default:
      return Internal(std::move(m));
  }
}

}  // namespace sherlock::dds
