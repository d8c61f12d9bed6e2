#include "server/common/input.h"

#include <filesystem>

#include "engine/sources/pcd_file.h"
#include "engine/sources/png_pair.h"

namespace sherlock {

Result<std::shared_ptr<const Frame>> LoadInputFrame(const std::string& path) {
  if (std::filesystem::is_directory(path)) {
    SHERLOCK_ASSIGN_OR_RETURN(Frame frame, LoadRoboSherlockFolder(path));
    return std::make_shared<const Frame>(std::move(frame));
  }
  if (!std::filesystem::exists(path)) return NotFound("input '" + path + "' not found");
  if (std::filesystem::path(path).extension() == ".pcd") {
    SHERLOCK_ASSIGN_OR_RETURN(Frame frame, LoadPcdFrame(path));
    return std::make_shared<const Frame>(std::move(frame));
  }
  return InvalidArgument(
      "input '" + path +
      "': unknown layout (expected a .pcd file or a folder of rgb_/depth_ PNG pairs)");
}

}  // namespace sherlock
