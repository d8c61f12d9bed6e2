# Semantic map of the built-in supermarket shelf (config/scenes/supermarket-shelf.yaml), in its
# world frame (metres, z up): one region per shelf floor, each up to the floor above it.
frame: world
regions:
  - {name: shelf_floor_0, category: ShelfFloor, relation: on, min: [-0.60, 0.10, 0.08], max: [0.60, 0.50, 0.48]}
  - {name: shelf_floor_1, category: ShelfFloor, relation: on, min: [-0.60, 0.10, 0.48], max: [0.60, 0.50, 0.88]}
  - {name: shelf_floor_2, category: ShelfFloor, relation: on, min: [-0.60, 0.10, 0.88], max: [0.60, 0.50, 1.28]}
  - {name: shelf_floor_3, category: ShelfFloor, relation: on, min: [-0.60, 0.10, 1.28], max: [0.60, 0.50, 1.70]}
