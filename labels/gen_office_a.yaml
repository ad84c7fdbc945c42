# navfeat labels (format: docs/labels.md). Positions in metres, map frame.
version: 1
map: ../maps/gen_office_a.yaml
split: train
features:
  - id: "d001"
    class: open_room
    position: [-26.8666, -6.1491]
    door:
      jamb_a: [-27.3697, -6.1491]
      jamb_b: [-26.3634, -6.1491]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d002"
    class: closed_room
    position: [-22.431, -6.1491]
    door:
      jamb_a: [-22.8865, -6.1491]
      jamb_b: [-21.9754, -6.1491]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d003"
    class: closed_room
    position: [-26.544, -8.3412]
    door:
      jamb_a: [-26.9816, -8.3412]
      jamb_b: [-26.1063, -8.3412]
      hinge: b
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d004"
    class: closed_room
    position: [-23.4064, -8.3412]
    door:
      jamb_a: [-23.8486, -8.3412]
      jamb_b: [-22.9641, -8.3412]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d005"
    class: closed_room
    position: [-2.9214, -6.1491]
    door:
      jamb_a: [-3.3539, -6.1491]
      jamb_b: [-2.4888, -6.1491]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d006"
    class: closed_room
    position: [-2.6961, -8.3412]
    door:
      jamb_a: [-3.1515, -8.3412]
      jamb_b: [-2.2407, -8.3412]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d007"
    class: closed_room
    position: [-4.9396, -15.6066]
    door:
      jamb_a: [-4.9396, -15.1454]
      jamb_b: [-4.9396, -16.0677]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d008"
    class: closed_room
    position: [-6.5558, -9.8631]
    door:
      jamb_a: [-6.5558, -9.2855]
      jamb_b: [-6.5558, -10.4407]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d009"
    class: open_room
    position: [-6.5558, -13.8764]
    door:
      jamb_a: [-6.5558, -13.4072]
      jamb_b: [-6.5558, -14.3455]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 109.9
  - id: "d010"
    class: closed_room
    position: [14.2653, -10.6621]
    door:
      jamb_a: [14.2653, -10.1587]
      jamb_b: [14.2653, -11.1655]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d011"
    class: closed_room
    position: [12.1472, -10.2439]
    door:
      jamb_a: [12.1472, -9.7739]
      jamb_b: [12.1472, -10.7139]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d012"
    class: closed_room
    position: [12.1472, -4.4579]
    door:
      jamb_a: [12.1472, -5.0026]
      jamb_b: [12.1472, -3.9132]
      hinge: b
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d013"
    class: closed_room
    position: [14.2653, -3.5411]
    door:
      jamb_a: [14.2653, -4.0825]
      jamb_b: [14.2653, -2.9996]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d014"
    class: closed_room
    position: [14.2653, -16.0819]
    door:
      jamb_a: [14.2653, -15.6492]
      jamb_b: [14.2653, -16.5146]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d015"
    class: closed_room
    position: [14.2653, -19.0074]
    door:
      jamb_a: [14.2653, -18.5655]
      jamb_b: [14.2653, -19.4492]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d016"
    class: closed_room
    position: [12.1472, -17.2708]
    door:
      jamb_a: [12.1472, -16.8058]
      jamb_b: [12.1472, -17.7357]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d017"
    class: closed_room
    position: [9.5446, 2.046]
    door:
      jamb_a: [9.9947, 2.046]
      jamb_b: [9.0945, 2.046]
      hinge: a
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d018"
    class: open_room
    position: [-8.2767, -6.1491]
    door:
      jamb_a: [-8.8097, -6.1491]
      jamb_b: [-7.7437, -6.1491]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d019"
    class: open_room
    position: [-12.7755, -4.4407]
    door:
      jamb_a: [-12.7755, -4.9361]
      jamb_b: [-12.7755, -3.9454]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 97.5
  - id: "d020"
    class: open_room
    position: [-12.7755, -0.3136]
    door:
      jamb_a: [-12.7755, -0.7426]
      jamb_b: [-12.7755, 0.1154]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d021"
    class: open_room
    position: [-12.7755, 4.8959]
    door:
      jamb_a: [-12.7755, 4.4618]
      jamb_b: [-12.7755, 5.33]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d022"
    class: open_room
    position: [-10.9378, 2.7744]
    door:
      jamb_a: [-10.9378, 2.3049]
      jamb_b: [-10.9378, 3.2439]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d023"
    class: open_room
    position: [-10.9378, 7.0327]
    door:
      jamb_a: [-10.9378, 6.5801]
      jamb_b: [-10.9378, 7.4853]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 82.4
  - id: "d024"
    class: open_room
    position: [-15.5869, -8.3412]
    door:
      jamb_a: [-16.0016, -8.3412]
      jamb_b: [-15.1721, -8.3412]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 170.2
  - id: "d025"
    class: open_room
    position: [-19.338, 1.1456]
    door:
      jamb_a: [-19.338, 0.5588]
      jamb_b: [-19.338, 1.7324]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d026"
    class: open_room
    position: [25.6941, -12.1404]
    door:
      jamb_a: [25.1769, -12.1404]
      jamb_b: [26.2113, -12.1404]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 146.3
  - id: "d027"
    class: closed_room
    position: [22.3668, -12.1404]
    door:
      jamb_a: [21.9392, -12.1404]
      jamb_b: [22.7943, -12.1404]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d028"
    class: open_room
    position: [23.0095, -14.1086]
    door:
      jamb_a: [22.552, -14.1086]
      jamb_b: [23.4669, -14.1086]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d029"
    class: open_room
    position: [20.4171, -2.2268]
    door:
      jamb_a: [20.4171, -2.689]
      jamb_b: [20.4171, -1.7647]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d030"
    class: closed_room
    position: [22.8459, 10.4618]
    door:
      jamb_a: [22.4138, 10.4618]
      jamb_b: [23.278, 10.4618]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d031"
    class: open_room
    position: [24.628, 17.2727]
    door:
      jamb_a: [24.628, 16.816]
      jamb_b: [24.628, 17.7293]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d032"
    class: open_room
    position: [26.6528, 12.8371]
    door:
      jamb_a: [26.6528, 12.3906]
      jamb_b: [26.6528, 13.2835]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d033"
    class: closed_room
    position: [26.6528, 16.5549]
    door:
      jamb_a: [26.6528, 16.0649]
      jamb_b: [26.6528, 17.0449]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d034"
    class: closed_room
    position: [13.5527, 12.4903]
    door:
      jamb_a: [13.5527, 11.9033]
      jamb_b: [13.5527, 13.0773]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d035"
    class: closed_room
    position: [15.3458, 13.405]
    door:
      jamb_a: [15.3458, 12.971]
      jamb_b: [15.3458, 13.8389]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d036"
    class: open_room
    position: [15.3458, 15.7642]
    door:
      jamb_a: [15.3458, 15.2994]
      jamb_b: [15.3458, 16.2289]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d037"
    class: open_room
    position: [-19.1711, 8.3853]
    door:
      jamb_a: [-18.7313, 8.3853]
      jamb_b: [-19.6109, 8.3853]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d038"
    class: open_room
    position: [-15.5927, 10.1248]
    door:
      jamb_a: [-15.0961, 10.1248]
      jamb_b: [-16.0893, 10.1248]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 144.9
  - id: "d039"
    class: closed_room
    position: [-17.6701, 12.2393]
    door:
      jamb_a: [-17.6701, 11.7722]
      jamb_b: [-17.6701, 12.7064]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d040"
    class: open_room
    position: [-22.0528, 10.1248]
    door:
      jamb_a: [-21.566, 10.1248]
      jamb_b: [-22.5395, 10.1248]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 173.1
  - id: "d041"
    class: open_room
    position: [-9.0788, 10.1248]
    door:
      jamb_a: [-9.6403, 10.1248]
      jamb_b: [-8.5173, 10.1248]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 175
  - id: "d042"
    class: closed_room
    position: [-5.4186, 10.1248]
    door:
      jamb_a: [-5.8841, 10.1248]
      jamb_b: [-4.9531, 10.1248]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d043"
    class: closed_room
    position: [18.5982, 4.6879]
    door:
      jamb_a: [18.5982, 4.1565]
      jamb_b: [18.5982, 5.2193]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d044"
    class: closed_room
    position: [20.4171, 3.584]
    door:
      jamb_a: [20.4171, 2.9927]
      jamb_b: [20.4171, 4.1753]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d045"
    class: closed_room
    position: [20.4171, 6.9447]
    door:
      jamb_a: [20.4171, 6.4877]
      jamb_b: [20.4171, 7.4017]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d046"
    class: open_room
    position: [1.3646, -1.8563]
    door:
      jamb_a: [1.3646, -2.3885]
      jamb_b: [1.3646, -1.324]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 140.1
  - id: "d047"
    class: open_room
    position: [3.2537, -3.091]
    door:
      jamb_a: [3.2537, -3.5307]
      jamb_b: [3.2537, -2.6512]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 76.2
  - id: "c001"
    class: corridor
    position: [13.2062, -8.2412]
    intersection: j001
  - id: "c002"
    class: corridor
    position: [13.2062, -6.2491]
    intersection: j001
  - id: "c003"
    class: corridor
    position: [12.2472, -7.2452]
    intersection: j001
  - id: "c004"
    class: corridor
    position: [-5.0396, -7.2452]
    intersection: j002
  - id: "c005"
    class: corridor
    position: [-5.7477, -8.2412]
    intersection: j002
  - id: "c006"
    class: corridor
    position: [-6.4558, -7.2452]
    intersection: j002
  - id: "c007"
    class: corridor
    position: [13.2062, -0.9798]
    intersection: j003
  - id: "c008"
    class: corridor
    position: [12.2472, 0.4831]
    intersection: j003
  - id: "c009"
    class: corridor
    position: [13.2062, -12.2404]
    intersection: j004
  - id: "c010"
    class: corridor
    position: [13.2062, -14.0086]
    intersection: j004
  - id: "c011"
    class: corridor
    position: [14.1653, -13.1245]
    intersection: j004
  - id: "c012"
    class: corridor
    position: [-11.0378, -7.2452]
    intersection: j005
  - id: "c013"
    class: corridor
    position: [-11.8566, -6.2491]
    intersection: j005
  - id: "c014"
    class: corridor
    position: [-12.6755, -7.2452]
    intersection: j005
  - id: "c015"
    class: corridor
    position: [-11.8566, 8.4853]
    intersection: j006
  - id: "c016"
    class: corridor
    position: [-12.6755, 9.2551]
    intersection: j006
  - id: "c017"
    class: corridor
    position: [-11.0378, 9.2551]
    intersection: j006
  - id: "c018"
    class: corridor
    position: [-19.238, -7.2452]
    intersection: j007
  - id: "c019"
    class: corridor
    position: [-17.5248, -7.2452]
    intersection: j007
  - id: "c020"
    class: corridor
    position: [-18.3814, -6.2491]
    intersection: j007
  - id: "c021"
    class: corridor
    position: [18.6982, -13.1245]
    intersection: j008
  - id: "c022"
    class: corridor
    position: [20.3171, -13.1245]
    intersection: j008
  - id: "c023"
    class: corridor
    position: [19.5076, -12.2404]
    intersection: j008
  - id: "c024"
    class: corridor
    position: [20.3171, 9.6606]
    intersection: j009
  - id: "c025"
    class: corridor
    position: [18.6982, 9.6606]
    intersection: j009
  - id: "c026"
    class: corridor
    position: [19.5076, 8.9593]
    intersection: j009
  - id: "c027"
    class: corridor
    position: [19.5076, -5.2531]
    intersection: j010
  - id: "c028"
    class: corridor
    position: [19.5076, -3.8314]
    intersection: j010
  - id: "c029"
    class: corridor
    position: [20.3171, -4.5423]
    intersection: j010
  - id: "c030"
    class: corridor
    position: [24.728, 9.6606]
    intersection: j011
  - id: "c031"
    class: corridor
    position: [25.6404, 10.3618]
    intersection: j011
  - id: "c032"
    class: corridor
    position: [15.2458, 9.6606]
    intersection: j012
  - id: "c033"
    class: corridor
    position: [14.4493, 10.3618]
    intersection: j012
  - id: "c034"
    class: corridor
    position: [19.5076, 0.0217]
    intersection: j013
  - id: "c035"
    class: corridor
    position: [19.5076, 1.4894]
    intersection: j013
  - id: "c036"
    class: corridor
    position: [20.3171, 0.7555]
    intersection: j013
  - id: "c037"
    class: corridor
    position: [1.4646, -7.2452]
    intersection: j014
  - id: "c038"
    class: corridor
    position: [3.1537, -7.2452]
    intersection: j014
  - id: "c039"
    class: corridor
    position: [2.3092, -6.2491]
    intersection: j014
