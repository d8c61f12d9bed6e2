# Semantic map of the built-in breakfast scene (config/scenes/breakfast.yaml, scene:breakfast), in
# its world frame (metres, z up). Boxes are axis-aligned; an object is "on" a region when the base
# of its bounding box lies inside the region's box (a thing without a box, as a drawer's handle:
# its centre).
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
  # The counter's three drawer fronts (the scene's drawers: count 3 under the 1.4 m top, 20 cm high
  # at z 0.60-0.80, their fronts at y 0.02-0.04), numbered left to right as the robot facing the
  # counter (+y) sees them. A drawer's handle sticks out 2.5 cm in front of its front.
  - name: drawer_1
    category: Drawer
    relation: on
    min: [-0.70, -0.04, 0.60]
    max: [-0.235, 0.04, 0.80]
  - name: drawer_2
    category: Drawer
    relation: on
    min: [-0.232, -0.04, 0.60]
    max: [0.232, 0.04, 0.80]
  - name: drawer_3
    category: Drawer
    relation: on
    min: [0.235, -0.04, 0.60]
    max: [0.70, 0.04, 0.80]
