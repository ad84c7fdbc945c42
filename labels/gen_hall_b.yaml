# navfeat labels (format: docs/labels.md). Positions in metres, map frame.
version: 1
map: ../maps/gen_hall_b.yaml
features:
  - id: "d001"
    class: open_room
    position: [-5.8514, -11.75375]
    door:
      jamb_a: [-5.6955, -11.3499]
      jamb_b: [-6.0073, -12.1576]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 59.3
  - id: "d002"
    class: closed_room
    position: [-3.86625, -6.61215]
    door:
      jamb_a: [-3.7007, -6.1834]
      jamb_b: [-4.0318, -7.0409]
      hinge: b
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d003"
    class: closed_room
    position: [-7.7789, -10.357199999999999]
    door:
      jamb_a: [-7.6189, -9.9429]
      jamb_b: [-7.9389, -10.7715]
      hinge: b
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d004"
    class: closed_room
    position: [-6.3450500000000005, -6.64335]
    door:
      jamb_a: [-6.1905, -6.243]
      jamb_b: [-6.4996, -7.0437]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d005"
    class: open_room
    position: [3.77395, 9.2649]
    door:
      jamb_a: [3.2328, 9.3174]
      jamb_b: [4.3151, 9.2124]
      hinge: a
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 97.7
  - id: "d006"
    class: closed_room
    position: [7.35445, 8.917449999999999]
    door:
      jamb_a: [6.8954, 8.962]
      jamb_b: [7.8135, 8.8729]
      hinge: b
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d007"
    class: closed_room
    position: [6.181850000000001, 11.8316]
    door:
      jamb_a: [6.1283, 11.2801]
      jamb_b: [6.2354, 12.3831]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d008"
    class: closed_room
    position: [3.2817499999999997, 6.98405]
    door:
      jamb_a: [2.8133, 7.0295]
      jamb_b: [3.7502, 6.9386]
      hinge: b
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d009"
    class: closed_room
    position: [7.2282, 6.6011]
    door:
      jamb_a: [6.7927, 6.6434]
      jamb_b: [7.6637, 6.5588]
      hinge: a
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d010"
    class: closed_room
    position: [-9.3797, 3.9583]
    door:
      jamb_a: [-8.953, 3.9895]
      jamb_b: [-9.8064, 3.9271]
      hinge: a
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d011"
    class: closed_room
    position: [-10.14015, 6.21975]
    door:
      jamb_a: [-9.5775, 6.2609]
      jamb_b: [-10.7028, 6.1786]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d012"
    class: open_room
    position: [16.03755, 8.0749]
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
    position: [19.46425, 7.7424]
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
    position: [19.175449999999998, 5.44175]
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
    position: [-18.91415, 3.26105]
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
    position: [-18.789900000000003, 5.5872]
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
    position: [-15.57995, 11.67]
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
    position: [-11.73625, -13.90765]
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
    position: [-13.8994, -13.072500000000002]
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
    position: [-13.94335, -16.3106]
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
    position: [-16.84335, -11.9359]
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
    position: [-7.31525, 15.96965]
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
    position: [-3.62835, 16.75245]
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
    position: [-5.4147, 19.97555]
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
    position: [1.6280999999999999, -1.6242]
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
    position: [1.69555, 1.2718]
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
  - id: "c009"
    class: corridor
    position: [-4.337, -4.6368]
    intersection: h001
  - id: "c010"
    class: corridor
    position: [1.8259, 8.2897]
    intersection: h001
  - id: "c011"
    class: corridor
    position: [-6.6853, 5.3138]
    intersection: h001
  - id: "c012"
    class: corridor
    position: [-3.3354, 12.5063]
    intersection: h001
regions:
  - split: train
    polygon: [[-22.4, -22.7], [-22.4, 7.637], [22.1, 7.637], [22.1, -22.7]]
  - split: test
    polygon: [[-22.4, 7.637], [-22.4, 25.35], [22.1, 25.35], [22.1, 7.637]]
