# The paper's breakfast table: a kitchen counter with drawers below it, and on it a cereal box, a
# juice carton, a plate with a bowl on it, a cup, a knife and a spoon lying flat, and a glass.
# World frame: z up, metres; the counter's front faces -y, where the robot stands.
name: breakfast
seed: 7
camera: {position: [0.0, -0.55, 1.55], look_at: [0.0, 0.3, 0.85]}
room: {floor: grey, wall: white, back_wall_y: 0.62}
supports:
  - id: counter
    kind: table
    color: white
    center: [0.0, 0.3]
    size: [1.4, 0.6]
    height: 0.85
    drawers: {count: 3, color: white, handle_color: grey}
objects:
  - {id: cereal, class: CerealBox, kind: box, color: green, size: [0.155, 0.076, 0.225],
     at: [-0.38, 0.42], yaw_deg: 10}
  - {id: juice, class: JuiceCarton, kind: box, color: red, size: [0.07, 0.07, 0.25],
     at: [-0.2, 0.48], yaw_deg: -15}
  - {id: plate, class: Plate, kind: plate, color: white, diameter: 0.27, height: 0.02,
     at: [0.05, 0.3]}
  - {id: bowl, class: Bowl, kind: bowl, color: white, diameter: 0.16, height: 0.07,
     at: [0.05, 0.3], on: plate}
  - {id: cup, class: Cup, kind: cup, color: yellow, diameter: 0.08, height: 0.095,
     at: [0.32, 0.42], yaw_deg: 30}
  - {id: knife, class: Knife, kind: flat, color: blue, size: [0.02, 0.18, 0.012],
     at: [0.24, 0.22], yaw_deg: 5}
  - {id: spoon, class: Spoon, kind: flat, color: blue, size: [0.035, 0.16, 0.015],
     at: [-0.14, 0.2], yaw_deg: -10}
  - {id: glass, class: DrinkingGlass, kind: glass, color: white, diameter: 0.07, height: 0.12,
     at: [0.45, 0.25]}
  - {id: milk, class: MilkCarton, kind: box, color: blue, size: [0.07, 0.07, 0.2],
     at: [-0.05, 0.5], present: false}
episode:
  rate_hz: 10
  duration_s: 12
  exposure_s: 0.03
  trajectory:  # looking around the counter; a fast head move from 6.0 s to 6.2 s
    - {t: 0.0, position: [0.0, -0.55, 1.55], look_at: [0.0, 0.3, 0.85]}
    - {t: 3.0, position: [0.0, -0.55, 1.55], look_at: [-0.3, 0.3, 0.85]}
    - {t: 6.0, position: [0.0, -0.55, 1.55], look_at: [0.0, 0.3, 0.85]}
    - {t: 6.2, position: [0.0, -0.55, 1.55], look_at: [0.4, 0.3, 0.85]}
    - {t: 9.0, position: [0.1, -0.5, 1.55], look_at: [0.2, 0.3, 0.85]}
    - {t: 12.0, position: [0.0, -0.55, 1.55], look_at: [0.0, 0.3, 0.85]}
  events:
    - {t: 2.0, action: place, object: milk}
    - {t: 4.0, action: move, object: cup, at: [0.3, 0.3], yaw_deg: 90}
    - {t: 7.0, action: pick, object: spoon, lift_m: 0.25}
    - {t: 8.0, action: remove, object: spoon}
    - {t: 10.0, action: remove, object: juice}
