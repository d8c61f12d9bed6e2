# A supermarket shelf: four shelf floors with products in facings, grey product separators between
# the facings, and price tags with barcodes as thin strips on the floors' front edges. Each facing
# holds `rows` products one behind the other, pushed to the back (shoppers take from the front).
# World frame: z up, metres; the shelf faces -y.
name: supermarket-shelf
seed: 13
camera: {position: [0.0, -1.1, 1.1], look_at: [0.0, 0.3, 0.75]}
room: {floor: grey, wall: white}
supports:
  - id: shelf
    kind: shelf
    color: white
    center: [0.0, 0.3]
    size: [1.2, 0.4]
    floors: [0.1, 0.5, 0.9, 1.3]
    price_tags: white
    tag_spacing: 0.3
    separators: grey
objects:
  - {id: detergent, class: DetergentBottle, kind: bottle, color: orange, cap: white,
     diameter: 0.09, height: 0.28, at: [-0.48, 0.25], on: shelf/0,
     facings: {count: 7, step: [0.16, 0.0], rows: [3, 1, 4, 2, 2, 3, 1]}}
  - {id: cereal, class: CerealBox, kind: box, color: green, size: [0.19, 0.07, 0.28],
     at: [-0.45, 0.25], on: shelf/1, facings: {count: 5, step: [0.22, 0.0], rows: [4, 2, 5, 1, 3]}}
  - {id: can, class: Can, kind: cylinder, color: red, diameter: 0.066, height: 0.12,
     at: [-0.52, 0.22], on: shelf/2, facings: {count: 8, step: [0.075, 0.0], rows: [5, 3, 1, 4, 2, 5, 3, 2]}}
  - {id: tea, class: TeaBox, kind: box, color: magenta, size: [0.13, 0.07, 0.08],
     at: [0.19, 0.22], on: shelf/2, facings: {count: 3, step: [0.15, 0.0], rows: [2, 4, 1]}}
  - {id: pasta, class: PastaBox, kind: box, color: yellow, size: [0.12, 0.06, 0.2],
     at: [-0.4, 0.25], on: shelf/3, facings: {count: 6, step: [0.15, 0.0], rows: [6, 2, 4, 1, 3, 5]}}
