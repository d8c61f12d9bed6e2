#pragma once

#include <string>

namespace sherlock {

/// The config folder: $SHERLOCK_CONFIG_DIR, else the one this build was configured with.
std::string ConfigDir();
/// The shared sample data folder: $SHERLOCK_DATA_DIR, else the build's default (../shared/data).
std::string DataDir();
/// `name` under ConfigDir()/pipelines, adding ".yaml" when it has no extension; a path with a
/// slash is returned as it is.
std::string PipelinePath(const std::string& name);

}  // namespace sherlock
