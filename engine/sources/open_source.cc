#include "engine/sources/open_source.h"

#include <filesystem>

#include "engine/recording/replay_source.h"
#include "engine/scene/builtin_scenes.h"
#include "engine/scene/renderer.h"
#include "engine/scene/scene_yaml.h"
#include "engine/sources/episode_source.h"
#include "engine/sources/pcd_file.h"
#include "engine/sources/png_pair.h"
#include "engine/sources/single_frame_source.h"
#include "engine/sources/tum_sequence.h"

namespace sherlock {
namespace {

constexpr char kScenePrefix[] = "scene:";

Result<Scene> LoadSceneInput(const std::string& spec) {
  const std::filesystem::path path(spec);
  if (path.extension() == ".yaml" || path.extension() == ".yml") return LoadSceneFile(spec);
  return LoadBuiltinScene(spec);
}

Status UnknownLayout(const std::string& input) {
  return InvalidArgument("input '" + input +
                         "': unknown layout (expected scene:<name>, a .pcd file, a .rec "
                         "recording, a TUM folder with rgb.txt and depth.txt, or a folder of "
                         "rgb_/depth_ PNG pairs)");
}

}  // namespace

Result<std::unique_ptr<FrameSource>> OpenFrameSource(const std::string& input, bool loop) {
  namespace fs = std::filesystem;
  if (input.rfind(kScenePrefix, 0) == 0) {
    SHERLOCK_ASSIGN_OR_RETURN(Scene scene, LoadSceneInput(input.substr(sizeof(kScenePrefix) - 1)));
    return std::unique_ptr<FrameSource>(
        std::make_unique<EpisodeSource>(std::move(scene), RenderOptions{}, 0, loop));
  }
  if (fs::is_directory(input)) {
    if (IsTumFolder(input)) {
      SHERLOCK_ASSIGN_OR_RETURN(auto tum, TumSequenceSource::Open(input));
      return std::unique_ptr<FrameSource>(std::move(tum));
    }
    SHERLOCK_ASSIGN_OR_RETURN(Frame frame, LoadRoboSherlockFolder(input));
    return std::unique_ptr<FrameSource>(std::make_unique<SingleFrameSource>(
        std::make_shared<const Frame>(std::move(frame)), "RoboSherlock folder " + input, loop));
  }
  if (!fs::exists(input)) return NotFound("input '" + input + "' not found");
  const std::string ext = fs::path(input).extension().string();
  if (ext == ".pcd") {
    SHERLOCK_ASSIGN_OR_RETURN(Frame frame, LoadPcdFrame(input));
    return std::unique_ptr<FrameSource>(std::make_unique<SingleFrameSource>(
        std::make_shared<const Frame>(std::move(frame)), "PCD file " + input, loop));
  }
  if (ext == ".rec") {
    ReplayOptions options;
    options.loop = loop;
    SHERLOCK_ASSIGN_OR_RETURN(auto replay, ReplaySource::Open(input, options));
    return std::unique_ptr<FrameSource>(std::move(replay));
  }
  return UnknownLayout(input);
}

Result<std::shared_ptr<const Frame>> LoadOneFrame(const std::string& input,
                                                  std::optional<uint64_t> seed) {
  if (input.rfind(kScenePrefix, 0) == 0) {
    SHERLOCK_ASSIGN_OR_RETURN(Scene scene, LoadSceneInput(input.substr(sizeof(kScenePrefix) - 1)));
    Frame frame =
        SceneRenderer::Render(scene, scene.DefaultCameraPose(), seed.value_or(scene.seed));
    return std::make_shared<const Frame>(std::move(frame));
  }
  if (seed) return InvalidArgument("a render seed is for scene: inputs, not '" + input + "'");
  if (std::filesystem::path(input).extension() == ".rec") {
    // Unpaced: the first frame of a recording, at once.
    ReplayOptions options;
    options.speed = 0;
    SHERLOCK_ASSIGN_OR_RETURN(auto replay, ReplaySource::Open(input, options));
    return replay->Next();
  }
  SHERLOCK_ASSIGN_OR_RETURN(auto source, OpenFrameSource(input));
  return source->Next();
}

}  // namespace sherlock
