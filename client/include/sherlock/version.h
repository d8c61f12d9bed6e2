#pragma once

/// Sherlock's client library. Public headers use standard C++ only: no DDS, PCL or OpenCV types.

namespace sherlock::client {

/// The library's version, "major.minor.patch".
const char* Version();

/// The wire protocol version this library speaks (idl/sherlock.idl, kProtocolVersion).
int ProtocolVersion();

}  // namespace sherlock::client
