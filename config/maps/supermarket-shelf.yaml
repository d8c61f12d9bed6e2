# Semantic map of the built-in supermarket shelf (config/scenes/supermarket-shelf.yaml), in its
# world frame (metres, z up): one region per shelf floor, each up to the floor above it, from 5 cm
# in front of the shelf front (y 0.1): the floors' front edges (y 0.097) and price labels are on it.
frame: world
regions:
  - {name: shelf_floor_0, category: ShelfFloor, relation: on, min: [-0.60, 0.05, 0.08], max: [0.60, 0.50, 0.48]}
  - {name: shelf_floor_1, category: ShelfFloor, relation: on, min: [-0.60, 0.05, 0.48], max: [0.60, 0.50, 0.88]}
  - {name: shelf_floor_2, category: ShelfFloor, relation: on, min: [-0.60, 0.05, 0.88], max: [0.60, 0.50, 1.28]}
  - {name: shelf_floor_3, category: ShelfFloor, relation: on, min: [-0.60, 0.05, 1.28], max: [0.60, 0.50, 1.70]}
