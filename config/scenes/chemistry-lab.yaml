# A chemistry-lab bench (the paper's pipetting scenario): bottles with caps, a tube rack with
# tubes, a pipette tip box and a pipette. World frame: z up, metres; the bench front faces -y.
name: chemistry-lab
seed: 11
camera: {position: [0.0, -0.5, 1.5], look_at: [0.0, 0.3, 0.9]}
room: {floor: grey, wall: white, back_wall_y: 0.66}
supports:
  - id: bench
    kind: table
    color: grey
    center: [0.0, 0.3]
    size: [1.6, 0.7]
    height: 0.9
    drawers: {count: 4, color: white, handle_color: black}
objects:
  - {id: bottle_blue, class: Bottle, kind: bottle, color: white, cap: blue, diameter: 0.07,
     height: 0.2, at: [-0.4, 0.45]}
  - {id: bottle_red, class: Bottle, kind: bottle, color: brown, cap: red, diameter: 0.08,
     height: 0.22, at: [-0.28, 0.5]}
  - {id: rack, class: TubeRack, kind: box, color: yellow, size: [0.22, 0.06, 0.05],
     at: [0.05, 0.4]}
  - {id: tube, class: Tube, kind: cylinder, color: cyan, diameter: 0.016, height: 0.1,
     at: [-0.03, 0.4], on: rack, facings: {count: 5, step: [0.04, 0.0]}}
  - {id: tips, class: PipetteTipBox, kind: box, color: blue, size: [0.12, 0.08, 0.06],
     at: [0.35, 0.35], yaw_deg: 8}
  - {id: pipette, class: Pipette, kind: flat, color: white, size: [0.2, 0.025, 0.02],
     at: [0.1, 0.2], yaw_deg: 15}
  - {id: trash, class: TrashBox, kind: box, color: red, size: [0.1, 0.1, 0.12],
     at: [0.55, 0.5]}
