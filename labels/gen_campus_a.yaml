# navfeat labels (format: docs/labels.md). Positions in metres, map frame.
version: 1
map: ../maps/gen_campus_a.yaml
split: train
features:
  - id: "d001"
    class: closed_room
    position: [-16.6775, 1.7359]
    door:
      jamb_a: [-17.1313, 1.6233]
      jamb_b: [-16.2236, 1.8485]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d002"
    class: closed_room
    position: [-12.5702, 2.7549]
    door:
      jamb_a: [-13.0559, 2.6344]
      jamb_b: [-12.0845, 2.8754]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d003"
    class: open_room
    position: [-15.4331, 0.0224]
    door:
      jamb_a: [-15.8407, -0.0787]
      jamb_b: [-15.0254, 0.1236]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 82.4
  - id: "d004"
    class: closed_room
    position: [-12.6521, 0.7124]
    door:
      jamb_a: [-13.089, 0.604]
      jamb_b: [-12.2153, 0.8208]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d005"
    class: open_room
    position: [-5.3629, 4.543]
    door:
      jamb_a: [-5.9059, 4.4083]
      jamb_b: [-4.8198, 4.6777]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 100
  - id: "d006"
    class: closed_room
    position: [-1.6829, 5.456]
    door:
      jamb_a: [-2.0956, 5.3536]
      jamb_b: [-1.2702, 5.5584]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d007"
    class: open_room
    position: [-5.9406, 2.3775]
    door:
      jamb_a: [-6.354, 2.2749]
      jamb_b: [-5.5272, 2.4801]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 83.7
  - id: "d008"
    class: open_room
    position: [-2.5776, 3.2119]
    door:
      jamb_a: [-3.0331, 3.0989]
      jamb_b: [-2.1221, 3.3249]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 93.1
  - id: "d009"
    class: closed_room
    position: [-0.4341, 3.7437]
    door:
      jamb_a: [-0.8511, 3.6402]
      jamb_b: [-0.017, 3.8472]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d010"
    class: open_room
    position: [-8.8812, -4.5139]
    door:
      jamb_a: [-8.9842, -4.0986]
      jamb_b: [-8.7782, -4.9291]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 96.5
  - id: "d011"
    class: closed_room
    position: [17.3554, 6.4552]
    door:
      jamb_a: [17.2517, 6.8736]
      jamb_b: [17.4592, 6.0369]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d012"
    class: open_room
    position: [18.0298, 3.7372]
    door:
      jamb_a: [17.925, 4.1595]
      jamb_b: [18.1346, 3.3149]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d013"
    class: open_room
    position: [15.7238, 5.238]
    door:
      jamb_a: [15.6237, 5.6413]
      jamb_b: [15.8238, 4.8347]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 52.2
  - id: "d014"
    class: closed_room
    position: [16.8961, 0.5127]
    door:
      jamb_a: [16.7915, 0.9342]
      jamb_b: [17.0007, 0.0912]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d015"
    class: closed_room
    position: [14.7012, 1.7921]
    door:
      jamb_a: [15.1394, 1.9008]
      jamb_b: [14.2629, 1.6833]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d016"
    class: open_room
    position: [14.1376, 11.6316]
    door:
      jamb_a: [14.2502, 11.1775]
      jamb_b: [14.0249, 12.0856]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 168
  - id: "d017"
    class: closed_room
    position: [13.4046, 14.586]
    door:
      jamb_a: [13.5252, 14.0997]
      jamb_b: [13.2839, 15.0722]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d018"
    class: closed_room
    position: [15.6485, 13.3357]
    door:
      jamb_a: [15.7526, 12.9159]
      jamb_b: [15.5443, 13.7554]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d019"
    class: open_room
    position: [-5.6608, -9.6535]
    door:
      jamb_a: [-5.771, -9.2094]
      jamb_b: [-5.5506, -10.0977]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 88.5
  - id: "d020"
    class: closed_room
    position: [1.0046, -6.1439]
    door:
      jamb_a: [0.5799, -6.2492]
      jamb_b: [1.4292, -6.0385]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d021"
    class: closed_room
    position: [-14.1, -9.8913]
    door:
      jamb_a: [-13.6874, -9.789]
      jamb_b: [-14.5126, -9.9937]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d022"
    class: closed_room
    position: [-10.6982, -9.0473]
    door:
      jamb_a: [-10.2898, -8.946]
      jamb_b: [-11.1065, -9.1486]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d023"
    class: open_room
    position: [-19.1059, -11.1333]
    door:
      jamb_a: [-18.6763, -11.0267]
      jamb_b: [-19.5354, -11.2398]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 112.9
  - id: "d024"
    class: open_room
    position: [-17.7768, -8.9218]
    door:
      jamb_a: [-17.3476, -8.8153]
      jamb_b: [-18.206, -9.0283]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 89.9
  - id: "d025"
    class: closed_room
    position: [-4.1114, -15.8987]
    door:
      jamb_a: [-4.2306, -15.4181]
      jamb_b: [-3.9922, -16.3792]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d026"
    class: closed_room
    position: [-3.5298, -18.2427]
    door:
      jamb_a: [-3.6428, -17.7873]
      jamb_b: [-3.4168, -18.6981]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d027"
    class: closed_room
    position: [-6.3158, -14.854]
    door:
      jamb_a: [-6.4506, -14.3109]
      jamb_b: [-6.1811, -15.3971]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d028"
    class: closed_room
    position: [-5.1339, -19.6181]
    door:
      jamb_a: [-5.2375, -19.2004]
      jamb_b: [-5.0302, -20.0358]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d029"
    class: open_room
    position: [-7.9191, -17.607]
    door:
      jamb_a: [-7.4372, -17.4874]
      jamb_b: [-8.4009, -17.7265]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d030"
    class: closed_room
    position: [-17.4793, -16.0492]
    door:
      jamb_a: [-17.0585, -15.9448]
      jamb_b: [-17.9001, -16.1536]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d031"
    class: open_room
    position: [-14.2489, -15.2477]
    door:
      jamb_a: [-13.7979, -15.1358]
      jamb_b: [-14.6998, -15.3596]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d032"
    class: closed_room
    position: [21.5374, -2.2678]
    door:
      jamb_a: [21.1626, -2.0065]
      jamb_b: [21.9122, -2.529]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d033"
    class: closed_room
    position: [21.1689, -6.1188]
    door:
      jamb_a: [20.8116, -5.8697]
      jamb_b: [21.5261, -6.3679]
      hinge: a
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d034"
    class: closed_room
    position: [6.4323, -2.9156]
    door:
      jamb_a: [6.0063, -3.0213]
      jamb_b: [6.8583, -2.8099]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d035"
    class: open_room
    position: [6.3873, -8.1432]
    door:
      jamb_a: [6.0016, -7.8286]
      jamb_b: [6.773, -8.4578]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d036"
    class: closed_room
    position: [-22.706, -4.2166]
    door:
      jamb_a: [-22.525, -3.659]
      jamb_b: [-22.887, -4.7741]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d037"
    class: open_room
    position: [4.9826, 7.1097]
    door:
      jamb_a: [4.5494, 7.0022]
      jamb_b: [5.4158, 7.2172]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 87.7
  - id: "d038"
    class: closed_room
    position: [5.0066, 5.0935]
    door:
      jamb_a: [4.5924, 4.9907]
      jamb_b: [5.4208, 5.1963]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d039"
    class: closed_room
    position: [-1.3394, 16.4092]
    door:
      jamb_a: [-1.2347, 15.987]
      jamb_b: [-1.4442, 16.8314]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d040"
    class: open_room
    position: [-0.4723, 12.9139]
    door:
      jamb_a: [-0.3661, 12.4861]
      jamb_b: [-0.5784, 13.3417]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 101.6
  - id: "d041"
    class: closed_room
    position: [1.6632, 12.0798]
    door:
      jamb_a: [1.7721, 11.641]
      jamb_b: [1.5543, 12.5186]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d042"
    class: open_room
    position: [9.4939, 18.8943]
    door:
      jamb_a: [9.9427, 19.0056]
      jamb_b: [9.0451, 18.7829]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 85.6
  - id: "d043"
    class: open_room
    position: [5.2106, 17.8316]
    door:
      jamb_a: [5.6519, 17.9411]
      jamb_b: [4.7693, 17.7221]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 69.2
  - id: "c001"
    class: corridor
    position: [-19.6494, -0.0125]
    intersection: j001
  - id: "c002"
    class: corridor
    position: [-20.2135, -0.4278]
    intersection: j001
  - id: "c003"
    class: corridor
    position: [16.012, 7.9733]
    intersection: j002
  - id: "c004"
    class: corridor
    position: [15.6092, 9.5967]
    intersection: j002
  - id: "c005"
    class: corridor
    position: [15.0405, 8.594]
    intersection: j002
  - id: "c006"
    class: corridor
    position: [-10.4169, 2.278]
    intersection: j003
  - id: "c007"
    class: corridor
    position: [-8.8659, 2.6628]
    intersection: j003
  - id: "c008"
    class: corridor
    position: [-9.44, 1.6587]
    intersection: j003
  - id: "c009"
    class: corridor
    position: [18.329, -1.3659]
    intersection: j004
  - id: "c010"
    class: corridor
    position: [18.5447, -2.2354]
    intersection: j004
  - id: "c011"
    class: corridor
    position: [13.8049, 16.8694]
    intersection: j005
  - id: "c012"
    class: corridor
    position: [12.6907, 18.0655]
    intersection: j005
  - id: "c013"
    class: corridor
    position: [-7.4157, -6.5006]
    intersection: j006
  - id: "c014"
    class: corridor
    position: [-7.0457, -7.9918]
    intersection: j006
  - id: "c015"
    class: corridor
    position: [-6.4552, -7.0538]
    intersection: j006
  - id: "c016"
    class: corridor
    position: [-8.0062, -7.4386]
    intersection: j006
  - id: "c017"
    class: corridor
    position: [8.3637, -3.3773]
    intersection: j007
  - id: "c018"
    class: corridor
    position: [9.4007, -2.3285]
    intersection: j007
  - id: "c019"
    class: corridor
    position: [-6.1791, -11.4847]
    intersection: j008
  - id: "c020"
    class: corridor
    position: [-5.8025, -13.0027]
    intersection: j008
  - id: "c021"
    class: corridor
    position: [-6.7663, -12.4361]
    intersection: j008
  - id: "c022"
    class: corridor
    position: [2.5435, -4.8212]
    intersection: j009
  - id: "c023"
    class: corridor
    position: [4.37, -4.3681]
    intersection: j009
  - id: "c024"
    class: corridor
    position: [2.7126, -3.9878]
    intersection: j009
  - id: "c025"
    class: corridor
    position: [4.2008, -5.2015]
    intersection: j009
  - id: "c026"
    class: corridor
    position: [1.5776, 5.2538]
    intersection: j010
  - id: "c027"
    class: corridor
    position: [3.1128, 5.6347]
    intersection: j010
  - id: "c028"
    class: corridor
    position: [2.1438, 6.256]
    intersection: j010
