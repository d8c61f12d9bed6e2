# Semantic map of the built-in chemistry-lab scene (config/scenes/chemistry-lab.yaml), in its
# world frame (metres, z up); an object is "on" a region when its base lies inside the box.
frame: world
regions:
  - name: bench_top
    category: Table
    relation: on
    min: [-0.80, -0.05, 0.88]  # the bench's top: 1.6 x 0.7 m centred at (0, 0.3), at z = 0.9
    max: [0.80, 0.65, 1.30]
