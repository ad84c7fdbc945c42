# navfeat labels (format: docs/labels.md). Positions in metres, map frame.
version: 1
map: t_junction.yaml
split: train
features:
  - id: "d1"
    class: open_room
    position: [3.45, 3.95]
    door:
      jamb_a: [3, 3.95]
      jamb_b: [3.9, 3.95]
      hinge: a
      swing: left
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "x1_w"
    class: corridor
    position: [5, 5]
    intersection: x1
  - id: "x1_e"
    class: corridor
    position: [7, 5]
    intersection: x1
  - id: "x1_n"
    class: corridor
    position: [6, 6]
    intersection: x1
regions:
  - split: test
    polygon: [[0, 0], [12, 0], [12, 4], [0, 4]]
