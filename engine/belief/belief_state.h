#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/base/result.h"
#include "engine/belief/belief_options.h"
#include "engine/belief/expert_reliability.h"
#include "engine/belief/frame_filter.h"
#include "engine/belief/observation.h"
#include "engine/belief/spatial_grid.h"
#include "engine/belief/world_snapshot.h"
#include "engine/frame/camera.h"
#include "engine/frame/image.h"

namespace sherlock {

class Cas;
class BeliefStore;

/// Where the camera was for one frame, to tell which objects it should have seen.
struct CameraView {
  std::optional<Eigen::Isometry3d> X_WC;  // unknown: objects are in the camera frame
  Intrinsics intrinsics;
  const DepthImage* depth_m = nullptr;  // for occlusion; null: nothing is occluded
  int64_t stamp_ns = 0;
};

/// What one frame did to the belief state.
struct UpdateReport {
  FrameVerdict verdict = FrameVerdict::kUse;
  int observations = 0;    // hypotheses with a position, in the region of interest
  int outside_region = 0;  // dropped by the region of interest
  int matched = 0;         // matched to an object near where it was
  int reidentified = 0;    // matched by appearance to an object that vanished elsewhere
  int created = 0;         // new tentative objects
  int missed = 0;          // objects that should have been seen and were not
  int forgotten = 0;       // tentative objects dropped
  int disappeared = 0;     // confirmed objects newly marked disappeared
  /// Hypothesis id -> object id, for every observation used.
  std::vector<std::pair<int, std::string>> assignments;
};

/// The robot's belief state: objects with stable ids across frames, fused annotations, and the
/// CAS consumers that keep it (frame filters, identity resolution, annotation merging).
///
/// Thread-safety: Update(), Integrate(), SetActiveRegions() and Acknowledge() belong to one
/// thread (the continuous loop). Snapshot() may be called from any thread at any time: it returns
/// an immutable WorldSnapshot that later updates never change.
class BeliefState {
 public:
  /// Opens the belief state; when options.persist_dir is set, restores it from the snapshot and
  /// log there (a corrupt log tail is cut and reported in recovery_report(), never fatal).
  static Result<std::unique_ptr<BeliefState>> Open(
      BeliefStateOptions options, ExpertReliabilities reliabilities = ExpertReliabilities());
  ~BeliefState();
  BeliefState(const BeliefState&) = delete;
  BeliefState& operator=(const BeliefState&) = delete;

  /// Runs the consumers on one analysed frame: frame filters, region of interest, identity
  /// resolution, annotation merging. Reads only perception results, never ground truth.
  UpdateReport Update(const Cas& cas);

  /// The region of interest, identity resolution and merging of `observations` seen from `view`
  /// (no frame filters: the frame was judged worth using).
  UpdateReport Integrate(std::vector<Observation> observations, const CameraView& view);

  /// The current state. Cheap: one pointer copy per object was paid by the last update.
  std::shared_ptr<const WorldSnapshot> Snapshot() const;

  /// Makes every change so far durable (appended to the log and fsync'd). The daemon calls it
  /// before publishing the world state or answering a query: what it acknowledges survives a
  /// SIGKILL. A no-op without persistence.
  Status Acknowledge();

  /// Adds what an inspect measured to object `id` (each keyword's value replaces the one held).
  /// Any thread (a query worker): the change is queued and made by the next Update or Integrate
  /// (the loop's next frame), then persisted and published with that frame's changes. An id that
  /// is gone by then is dropped.
  void AddInspected(const std::string& id, std::map<std::string, InspectedAttribute> values);

  /// Narrows the region of interest to the named regions of the semantic map (a pick and place:
  /// its source and destination). Empty: every region. Unknown names are InvalidArgument.
  Status SetActiveRegions(std::vector<std::string> names);

  /// What restoring from disk found ("" when nothing was wrong or nothing was persisted).
  const std::string& recovery_report() const { return recovery_report_; }
  const BeliefStateOptions& options() const { return options_; }

 private:
  BeliefState(BeliefStateOptions options, ExpertReliabilities reliabilities);

  struct Candidate {
    int observation;
    int slot;
    double cost;
  };
  double AppearanceCost(const Observation& obs, const BeliefObject& object) const;
  bool ExpectedVisible(const BeliefObject& object, const CameraView& view) const;
  bool InActiveRegion(const Eigen::Vector3d& p_W) const;
  std::string RegionOf(const Eigen::Vector3d& p_W) const;
  /// Gives the ids of newly disappeared objects back to look-alikes first seen just after they
  /// vanished (reappear_window_s); returns how many were merged.
  int MergeMovedObjects(const std::vector<std::string>& disappeared_ids);
  void Absorb(const Observation& obs, int64_t stamp_ns, bool jump, BeliefObject* object) const;
  int AddObject(std::shared_ptr<const BeliefObject> object);
  void ReplaceObject(int slot, std::shared_ptr<const BeliefObject> object);
  void RemoveObject(int slot);
  void Publish(int64_t stamp_ns);
  /// Makes the queued AddInspected changes; true when one changed an object.
  bool ApplyInspected();

  BeliefStateOptions options_;
  ExpertReliabilities reliabilities_;
  FrameFilter filter_;
  std::set<std::string> active_regions_;

  std::vector<std::shared_ptr<const BeliefObject>> objects_;  // slot -> object
  std::unordered_map<std::string, int> slot_of_id_;
  SpatialGrid grid_;
  std::set<int> vanished_slots_;  // confirmed objects marked disappeared
  uint64_t next_id_ = 1;
  uint64_t version_ = 0;

  std::unique_ptr<BeliefStore> store_;
  std::set<std::string> dirty_ids_;
  std::set<std::string> erased_ids_;
  std::string recovery_report_;

  std::mutex inspected_mu_;
  std::vector<std::pair<std::string, std::map<std::string, InspectedAttribute>>>
      pending_inspected_;  // guarded by inspected_mu_

  mutable std::mutex snapshot_mu_;
  std::shared_ptr<const WorldSnapshot> snapshot_;  // guarded by snapshot_mu_
};

}  // namespace sherlock
