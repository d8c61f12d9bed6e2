# The `belief:` section of the daemon config: the belief state and its consumers (engine/belief).
# Every key is optional; the values below are the defaults (BeliefStateOptions in
# engine/belief/belief_options.h documents each). Unknown keys are errors.
belief:
  identity:
    gate_radius_m: 0.12          # largest match distance for an object just seen
    gate_growth_per_s: 0.02      # time decay: the gate widens per second unseen (at most 3x)
    max_cost: 1.6                # largest total matching cost
    position_weight: 1.0         # distance / gate
    histogram_weight: 1.0        # 1 - Bhattacharyya coefficient of the colour histograms
    size_weight: 0.5             # relative difference of the largest extents
    attribute_weight: 0.3        # per disagreeing fused word (colour, shape, class)
    reappear_max_cost: 0.45      # appearance cost for a vanished object to be found elsewhere
    reappear_window_s: 3.0       # a look-alike first seen this soon after a vanished one is it
    confirm_after: 3             # frames before an object is published
    forget_tentative_after: 2    # misses before a tentative object is dropped
    disappear_after: 3           # misses before a confirmed object is marked disappeared
    max_view_distance_m: 3.5
    border_px: 20
    occlusion_margin_m: 0.08
    min_visible_share: 0.5       # of the top face's sampled points, for an object to be expected
    grid_cell_m: 0.25
  filters:
    blur: true
    min_blur_score: 60.0         # variance of the Laplacian, 8-bit grey levels squared
    camera_motion: true
    max_rotation_rad_per_s: 0.35
    max_translation_m_per_s: 0.25
    static_scene: true
    static_depth_change_m: 0.02
    static_changed_share: 0.001
    region_of_interest: true
  # The semantic map's regions (world frame, metres); empty: everything is of interest.
  regions: []
  persist_dir: ""                # empty: not persisted
  compact_after_records: 2000
  # Learned by `sherlock fusion --learn`; relative to the config folder; "": 70% for every expert.
  reliabilities_file: reliabilities.yaml
