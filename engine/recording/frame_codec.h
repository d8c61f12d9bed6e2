#pragma once

// Conversions between frames and their Protobuf messages; only the recording's .cc files include
// this (it pulls in the generated code).

#include "engine/cas/cas.h"
#include "engine/recording/recorded_frame.h"
#include "engine/recording/recording.pb.h"

namespace sherlock::internal {

/// Fills `out` with `frame` and, when `cas` is not null, its hypotheses and annotations.
void EncodeFrame(const Frame& frame, const Cas* cas, recording_pb::Frame* out);

/// The frame in `in`; DataLoss naming `where` when the message is inconsistent (image sizes that
/// do not match the intrinsics, a pose of the wrong length).
Result<RecordedFrame> DecodeFrame(const recording_pb::Frame& in, const std::string& where);

}  // namespace sherlock::internal
