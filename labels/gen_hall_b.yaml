# navfeat labels (format: docs/labels.md). Positions in metres, map frame.
version: 1
map: ../maps/gen_hall_b.yaml
features:
  - id: "d001"
    class: open_room
    position: [-5.785, -11.5817]
    door:
      jamb_a: [-5.6291, -11.1779]
      jamb_b: [-5.9409, -11.9855]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 59.3
  - id: "d002"
    class: closed_room
    position: [-3.7316, -6.2631]
    door:
      jamb_a: [-3.566, -5.8343]
      jamb_b: [-3.8971, -6.6919]
      hinge: b
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d003"
    class: closed_room
    position: [-7.6442, -10.0082]
    door:
      jamb_a: [-7.4842, -9.5938]
      jamb_b: [-7.8041, -10.4225]
      hinge: b
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d004"
    class: closed_room
    position: [-6.2103, -6.2943]
    door:
      jamb_a: [-6.0557, -5.8939]
      jamb_b: [-6.3648, -6.6946]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d005"
    class: open_room
    position: [3.6972, 9.2724]
    door:
      jamb_a: [3.156, 9.3249]
      jamb_b: [4.2383, 9.2199]
      hinge: a
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 97.7
  - id: "d006"
    class: closed_room
    position: [7.3016, 8.9227]
    door:
      jamb_a: [6.8425, 8.9672]
      jamb_b: [7.7606, 8.8781]
      hinge: b
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d007"
    class: closed_room
    position: [6.105, 11.839]
    door:
      jamb_a: [6.0515, 11.2875]
      jamb_b: [6.1585, 12.3905]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d008"
    class: closed_room
    position: [3.2049, 6.9916]
    door:
      jamb_a: [2.7365, 7.037]
      jamb_b: [3.6733, 6.9461]
      hinge: b
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d009"
    class: closed_room
    position: [7.1513, 6.6086]
    door:
      jamb_a: [6.7158, 6.6508]
      jamb_b: [7.5868, 6.5663]
      hinge: a
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d010"
    class: closed_room
    position: [-9.279, 3.9656]
    door:
      jamb_a: [-8.8523, 3.9968]
      jamb_b: [-9.7057, 3.9344]
      hinge: a
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d011"
    class: closed_room
    position: [-10.0395, 6.2271]
    door:
      jamb_a: [-9.4768, 6.2682]
      jamb_b: [-10.6021, 6.1859]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d012"
    class: open_room
    position: [16.0376, 8.0749]
    door:
      jamb_a: [15.6056, 8.1168]
      jamb_b: [16.4695, 8.033]
      hinge: a
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 88.1
  - id: "d013"
    class: closed_room
    position: [19.4643, 7.7424]
    door:
      jamb_a: [19.0325, 7.7843]
      jamb_b: [19.896, 7.7005]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d014"
    class: closed_room
    position: [19.1754, 5.4418]
    door:
      jamb_a: [18.6185, 5.4958]
      jamb_b: [19.7324, 5.3877]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d015"
    class: closed_room
    position: [-18.9142, 3.2611]
    door:
      jamb_a: [-18.4665, 3.2938]
      jamb_b: [-19.3618, 3.2283]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d016"
    class: closed_room
    position: [-18.7899, 5.5872]
    door:
      jamb_a: [-18.3214, 5.6215]
      jamb_b: [-19.2584, 5.5529]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d017"
    class: closed_room
    position: [-15.58, 11.67]
    door:
      jamb_a: [-15.5478, 11.2303]
      jamb_b: [-15.6121, 12.1097]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d018"
    class: open_room
    position: [-11.7363, -13.9077]
    door:
      jamb_a: [-11.2934, -14.0786]
      jamb_b: [-12.1791, -13.7367]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 94.5
  - id: "d019"
    class: closed_room
    position: [-13.8994, -13.0725]
    door:
      jamb_a: [-13.4187, -13.2581]
      jamb_b: [-14.3801, -12.8869]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d020"
    class: open_room
    position: [-13.9434, -16.3106]
    door:
      jamb_a: [-13.7879, -15.9079]
      jamb_b: [-14.0988, -16.7133]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d021"
    class: closed_room
    position: [-16.8434, -11.9359]
    door:
      jamb_a: [-16.4038, -12.1056]
      jamb_b: [-17.2829, -11.7662]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d022"
    class: closed_room
    position: [-15.5429, -9.4515]
    door:
      jamb_a: [-15.1165, -9.6161]
      jamb_b: [-15.9693, -9.2869]
      hinge: a
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d023"
    class: closed_room
    position: [-7.3153, 15.9697]
    door:
      jamb_a: [-7.0905, 15.5641]
      jamb_b: [-7.54, 16.3752]
      hinge: a
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d024"
    class: closed_room
    position: [-3.6284, 16.7525]
    door:
      jamb_a: [-3.4149, 16.3674]
      jamb_b: [-3.8418, 17.1375]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d025"
    class: open_room
    position: [-5.4147, 19.9755]
    door:
      jamb_a: [-5.1906, 19.5712]
      jamb_b: [-5.6388, 20.3799]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 51.4
  - id: "d026"
    class: open_room
    position: [1.6281, -1.6242]
    door:
      jamb_a: [1.6178, -2.0669]
      jamb_b: [1.6384, -1.1815]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d027"
    class: closed_room
    position: [1.6956, 1.2718]
    door:
      jamb_a: [1.6844, 0.7942]
      jamb_b: [1.7067, 1.7494]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "c001"
    class: corridor
    position: [-7.4481, -12.6947]
    intersection: j001
  - id: "c002"
    class: corridor
    position: [-8.8809, -13.5168]
    intersection: j001
  - id: "c003"
    class: corridor
    position: [9.6406, 7.5313]
    intersection: j002
  - id: "c004"
    class: corridor
    position: [11.543, 7.3467]
    intersection: j002
  - id: "c005"
    class: corridor
    position: [10.4905, 6.395]
    intersection: j002
  - id: "c006"
    class: corridor
    position: [-13.0551, 4.848]
    intersection: j003
  - id: "c007"
    class: corridor
    position: [-14.9606, 4.7087]
    intersection: j003
  - id: "c008"
    class: corridor
    position: [-14.0841, 5.821]
    intersection: j003
regions:
  - split: train
    polygon: [[-22.4, -22.7], [-22.4, 6.024], [22.1, 6.024], [22.1, -22.7]]
  - split: test
    polygon: [[-22.4, 6.024], [-22.4, 25.35], [22.1, 25.35], [22.1, 6.024]]
