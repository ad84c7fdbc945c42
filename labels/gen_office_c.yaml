# navfeat labels (format: docs/labels.md). Positions in metres, map frame.
version: 1
map: ../maps/gen_office_c.yaml
features:
  - id: "d001"
    class: closed_room
    position: [-3.8777, -18.0523]
    door:
      jamb_a: [-4.2768, -18.3317]
      jamb_b: [-3.4786, -17.7728]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d002"
    class: closed_room
    position: [17.0461, -1.4361]
    door:
      jamb_a: [17.318, -1.8245]
      jamb_b: [16.7741, -1.0477]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d003"
    class: closed_room
    position: [14.266, 2.5343]
    door:
      jamb_a: [14.5319, 2.1544]
      jamb_b: [14, 2.9141]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d004"
    class: closed_room
    position: [17.464, 2.698]
    door:
      jamb_a: [17.7479, 2.2925]
      jamb_b: [17.18, 3.1035]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d005"
    class: closed_room
    position: [0.4059, 17.7623]
    door:
      jamb_a: [0.7729, 18.0192]
      jamb_b: [0.0389, 17.5053]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d006"
    class: open_room
    position: [-5.1476, 13.8738]
    door:
      jamb_a: [-4.6869, 14.1963]
      jamb_b: [-5.6082, 13.5512]
      hinge: a
      swing: right
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d007"
    class: closed_room
    position: [-1.3299, 16.5469]
    door:
      jamb_a: [-1.0014, 16.7769]
      jamb_b: [-1.6584, 16.3168]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d008"
    class: closed_room
    position: [-8.7376, 11.3599]
    door:
      jamb_a: [-8.3837, 11.6077]
      jamb_b: [-9.0916, 11.1121]
      hinge: a
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d009"
    class: closed_room
    position: [-11.3018, 9.5644]
    door:
      jamb_a: [-10.951, 9.81]
      jamb_b: [-11.6526, 9.3188]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d010"
    class: open_room
    position: [-14.4252, 7.3775]
    door:
      jamb_a: [-14.0957, 7.6081]
      jamb_b: [-14.7546, 7.1468]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 98.5
  - id: "d011"
    class: open_room
    position: [-18.2615, 4.6913]
    door:
      jamb_a: [-17.8556, 4.9754]
      jamb_b: [-18.6673, 4.4071]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 156.5
  - id: "d012"
    class: closed_room
    position: [-2.547, 19.0073]
    door:
      jamb_a: [-2.2034, 19.2478]
      jamb_b: [-2.8906, 18.7667]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d013"
    class: open_room
    position: [-4.3614, 17.7368]
    door:
      jamb_a: [-3.9309, 18.0382]
      jamb_b: [-4.7918, 17.4354]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 161.9
  - id: "d014"
    class: closed_room
    position: [-13.8188, 11.1146]
    door:
      jamb_a: [-13.342, 11.4485]
      jamb_b: [-14.2956, 10.7808]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d015"
    class: closed_room
    position: [-13.3736, 13.3546]
    door:
      jamb_a: [-13.0516, 12.8948]
      jamb_b: [-13.6956, 13.8144]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d016"
    class: open_room
    position: [-19.9541, 6.8187]
    door:
      jamb_a: [-19.5534, 7.0993]
      jamb_b: [-20.3547, 6.5381]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d017"
    class: closed_room
    position: [-21.5875, 0.0108]
    door:
      jamb_a: [-21.8333, 0.3618]
      jamb_b: [-21.3417, -0.3403]
      hinge: a
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d018"
    class: closed_room
    position: [7.6967, -9.9478]
    door:
      jamb_a: [7.3246, -10.2084]
      jamb_b: [8.0688, -9.6873]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d019"
    class: closed_room
    position: [9.4754, -8.7023]
    door:
      jamb_a: [9.1091, -8.9588]
      jamb_b: [9.8418, -8.4458]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d020"
    class: closed_room
    position: [8.786, -12.4977]
    door:
      jamb_a: [8.4357, -12.743]
      jamb_b: [9.1363, -12.2524]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d021"
    class: closed_room
    position: [11.9753, -10.2645]
    door:
      jamb_a: [11.6028, -10.5254]
      jamb_b: [12.3479, -10.0036]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d022"
    class: open_room
    position: [11.753, -13.8468]
    door:
      jamb_a: [11.4825, -13.4606]
      jamb_b: [12.0234, -14.233]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 124.3
  - id: "d023"
    class: open_room
    position: [2.5649, -11.3781]
    door:
      jamb_a: [2.8121, -11.7311]
      jamb_b: [2.3177, -11.025]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 41.2
  - id: "d024"
    class: closed_room
    position: [-2.4295, -4.2455]
    door:
      jamb_a: [-2.1777, -4.605]
      jamb_b: [-2.6812, -3.8859]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d025"
    class: closed_room
    position: [-4.5564, -1.2079]
    door:
      jamb_a: [-4.2878, -1.5914]
      jamb_b: [-4.8249, -0.8244]
      hinge: b
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d026"
    class: closed_room
    position: [-6.2072, 1.1498]
    door:
      jamb_a: [-5.9182, 0.7371]
      jamb_b: [-6.4962, 1.5624]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d027"
    class: closed_room
    position: [2.5582, -7.3992]
    door:
      jamb_a: [2.8108, -7.76]
      jamb_b: [2.3055, -7.0384]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d028"
    class: closed_room
    position: [1.1111, -5.3327]
    door:
      jamb_a: [1.3471, -5.6696]
      jamb_b: [0.8752, -4.9957]
      hinge: b
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d029"
    class: closed_room
    position: [-0.9899, -2.3321]
    door:
      jamb_a: [-0.7307, -2.7023]
      jamb_b: [-1.2491, -1.9619]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d030"
    class: open_room
    position: [-4.2628, 2.3421]
    door:
      jamb_a: [-3.9914, 1.9544]
      jamb_b: [-4.5342, 2.7297]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 109.1
  - id: "d031"
    class: closed_room
    position: [-5.5143, 4.1293]
    door:
      jamb_a: [-5.2626, 3.77]
      jamb_b: [-5.7659, 4.4887]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d032"
    class: open_room
    position: [4.8427, 5.421]
    door:
      jamb_a: [4.5865, 5.787]
      jamb_b: [5.0989, 5.055]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 37.1
  - id: "d033"
    class: closed_room
    position: [18.3012, -5.8351]
    door:
      jamb_a: [17.8424, -6.1563]
      jamb_b: [18.7599, -5.5139]
      hinge: a
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d034"
    class: closed_room
    position: [3.8417, -15.9598]
    door:
      jamb_a: [3.4906, -16.2056]
      jamb_b: [4.1928, -15.7139]
      hinge: a
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d035"
    class: closed_room
    position: [-5.5625, -9.6658]
    door:
      jamb_a: [-5.2885, -10.0571]
      jamb_b: [-5.8365, -9.2745]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d036"
    class: closed_room
    position: [6.6455, -2.2806]
    door:
      jamb_a: [6.9864, -2.0419]
      jamb_b: [6.3045, -2.5193]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d037"
    class: open_room
    position: [12.8955, 9.2226]
    door:
      jamb_a: [13.1663, 8.8357]
      jamb_b: [12.6246, 9.6094]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d038"
    class: closed_room
    position: [10.9404, 12.0147]
    door:
      jamb_a: [11.2482, 11.575]
      jamb_b: [10.6325, 12.4544]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d039"
    class: closed_room
    position: [8.7597, 15.1291]
    door:
      jamb_a: [9.0086, 14.7735]
      jamb_b: [8.5107, 15.4846]
      hinge: b
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d040"
    class: closed_room
    position: [6.8516, 17.8541]
    door:
      jamb_a: [7.102, 17.4964]
      jamb_b: [6.6011, 18.2118]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d041"
    class: closed_room
    position: [-14.7419, -5.0349]
    door:
      jamb_a: [-14.9981, -4.6689]
      jamb_b: [-14.4856, -5.4008]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d042"
    class: open_room
    position: [-12.5178, -8.2112]
    door:
      jamb_a: [-12.7531, -7.8751]
      jamb_b: [-12.2824, -8.5473]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d043"
    class: open_room
    position: [-17.4421, -5.9094]
    door:
      jamb_a: [-17.6906, -5.5546]
      jamb_b: [-17.1937, -6.2641]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d044"
    class: closed_room
    position: [-10.2699, -16.1524]
    door:
      jamb_a: [-10.6068, -15.6713]
      jamb_b: [-9.933, -16.6335]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d045"
    class: open_room
    position: [-12.834, -12.4906]
    door:
      jamb_a: [-13.1238, -12.0766]
      jamb_b: [-12.5441, -12.9046]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 89
  - id: "d046"
    class: open_room
    position: [-15.471, -12.9449]
    door:
      jamb_a: [-15.1013, -12.6861]
      jamb_b: [-15.8407, -13.2038]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d047"
    class: open_room
    position: [-8.7031, -18.3901]
    door:
      jamb_a: [-8.962, -18.0202]
      jamb_b: [-8.4441, -18.76]
      hinge: b
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 90.4
  - id: "c001"
    class: corridor
    position: [-4.3838, -20.063]
    intersection: j001
  - id: "c002"
    class: corridor
    position: [-6.0854, -19.763]
    intersection: j001
  - id: "c003"
    class: corridor
    position: [19.1582, -2.0872]
    intersection: j002
  - id: "c004"
    class: corridor
    position: [18.8582, -3.7887]
    intersection: j002
  - id: "c005"
    class: corridor
    position: [1.8837, 20.4533]
    intersection: j003
  - id: "c006"
    class: corridor
    position: [3.5853, 20.1533]
    intersection: j003
  - id: "c007"
    class: corridor
    position: [-21.3583, 4.1791]
    intersection: j004
  - id: "c008"
    class: corridor
    position: [-21.6584, 2.4775]
    intersection: j004
  - id: "c009"
    class: corridor
    position: [6.1137, -12.7125]
    intersection: j005
  - id: "c010"
    class: corridor
    position: [4.5911, -12.2872]
    intersection: j005
  - id: "c011"
    class: corridor
    position: [4.47, -13.8635]
    intersection: j005
  - id: "c012"
    class: corridor
    position: [-7.387, 4.8193]
    intersection: j006
  - id: "c013"
    class: corridor
    position: [-7.3581, 6.5272]
    intersection: j006
  - id: "c014"
    class: corridor
    position: [-1.2681, 10.7914]
    intersection: j007
  - id: "c015"
    class: corridor
    position: [0.2581, 10.1725]
    intersection: j007
  - id: "c016"
    class: corridor
    position: [13.4524, -7.5739]
    intersection: j008
  - id: "c017"
    class: corridor
    position: [14.8397, -6.6025]
    intersection: j008
  - id: "c018"
    class: corridor
    position: [13.4453, -6.0874]
    intersection: j008
  - id: "c019"
    class: corridor
    position: [14.8468, -8.089]
    intersection: j008
  - id: "c020"
    class: corridor
    position: [10.8431, -2.3711]
    intersection: j009
  - id: "c021"
    class: corridor
    position: [9.4764, -1.8956]
    intersection: j009
  - id: "c022"
    class: corridor
    position: [-0.179, -17.1188]
    intersection: j010
  - id: "c023"
    class: corridor
    position: [1.1528, -16.1862]
    intersection: j010
  - id: "c024"
    class: corridor
    position: [-0.2139, -15.6517]
    intersection: j010
  - id: "c025"
    class: corridor
    position: [14.2715, 4.8919]
    intersection: j011
  - id: "c026"
    class: corridor
    position: [12.991, 6.7206]
    intersection: j011
  - id: "c027"
    class: corridor
    position: [14.6321, 6.507]
    intersection: j011
  - id: "c028"
    class: corridor
    position: [-18.7042, -1.7415]
    intersection: j012
  - id: "c029"
    class: corridor
    position: [-17.3359, -3.6956]
    intersection: j012
  - id: "c030"
    class: corridor
    position: [-17.0192, -2.0178]
    intersection: j012
regions:
  - split: train
    polygon: [[-3.212, -23.9], [29.5, -23.9], [29.5, 26.45], [-3.212, 26.45]]
  - split: test
    polygon: [[-29.1, -23.9], [-3.212, -23.9], [-3.212, 26.45], [-29.1, 26.45]]
