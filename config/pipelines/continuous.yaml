# The default continuous pipeline: what sherlockd runs on every frame while nobody asks anything.
# The daemon, the benchmarks (tests/benchmarks) and `sherlock evaluate` all load this file.
# Parameters tuned on the even-numbered mOSD learn scenes only; the odd ones are held out.
name: continuous
annotators:
  - DepthToCloud
  - OrganizedNormals
  - SupportPlanes
  - OrganizedClusters
  - Color
  - Geometry
  - Shape
  - name: Location
    params: {map: maps/robosherlock-kitchen.yaml}
  - BlurScore
  - CameraMotion
