# Semantic map of the built-in breakfast scene (config/scenes/breakfast.yaml, scene:breakfast), in
# its world frame (metres, z up). Boxes are axis-aligned; an object is "on" a region when the base
# of its bounding box lies inside the region's box.
frame: world
regions:
  - name: counter_top
    category: CounterTop
    relation: on
    min: [-0.70, 0.00, 0.83]   # the counter's top: 1.4 x 0.6 m centred at (0, 0.3), at z = 0.85
    max: [0.70, 0.60, 1.20]
  - name: floor
    category: Floor
    relation: on
    min: [-3.50, -3.00, -0.05]
    max: [3.50, 0.62, 0.10]
