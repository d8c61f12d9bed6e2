# The shelf-scanning pipeline: what `(scan (an object (type 'ShopItem')))` swaps in for the
# continuous one (the planner makes it from the knowledge base; tests/kb/expert_planning_test
# checks that it plans exactly these annotators). The shelf experts run on every frame of the scan
# and the belief state fuses their floors, separators and price labels over the frames.
# `sherlock analyze scene:supermarket-shelf --pipeline scan-shelf` runs it on one frame.
name: scan-shelf
annotators:
  - DepthToCloud
  - OrganizedNormals
  - SupportPlanes
  - OrganizedClusters
  - Color
  - Geometry
  - Shape
  - name: Location
    params: {map: maps/supermarket-shelf.yaml}
  - BlurScore
  - CameraMotion
  - ShelfFloors       # floors: lines fitted to the shelf front's horizontal bands
  - ShelfSeparators   # thin vertical structures above each floor edge
  - ShelfLabelStrips  # bright, barred runs under each floor edge
