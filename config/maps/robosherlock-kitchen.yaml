# Semantic map of the RoboSherlock sample's kitchen (../shared/data/robosherlock-sample), in the
# map frame of its viewpoint file (metres, z up). Boxes are axis-aligned; an object is "on" a
# region when the base of its bounding box lies inside the region's box.
frame: map
regions:
  - name: counter_top
    category: CounterTop
    relation: on
    min: [1.20, 0.30, 0.83]   # the counter surface is at z = 0.86
    max: [1.90, 1.40, 1.20]
  - name: floor
    category: Floor
    relation: on
    min: [0.50, 0.50, -0.05]
    max: [1.40, 2.20, 0.10]
