# navfeat labels (format: docs/labels.md). Positions in metres, map frame.
version: 1
map: ../maps/gen_office_d.yaml
features:
  - id: "d001"
    class: closed_room
    position: [-18.7207, 5.0665]
    door:
      jamb_a: [-19.1883, 5.0665]
      jamb_b: [-18.2531, 5.0665]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d002"
    class: closed_room
    position: [-19.6488, 3.2383]
    door:
      jamb_a: [-20.0514, 3.2383]
      jamb_b: [-19.2462, 3.2383]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d003"
    class: closed_room
    position: [-7.2423, 5.0665]
    door:
      jamb_a: [-7.841, 5.0665]
      jamb_b: [-6.6436, 5.0665]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d004"
    class: closed_room
    position: [-4.4822, 5.0665]
    door:
      jamb_a: [-4.9471, 5.0665]
      jamb_b: [-4.0173, 5.0665]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d005"
    class: closed_room
    position: [-5.5921, 8.4604]
    door:
      jamb_a: [-5.5921, 7.8698]
      jamb_b: [-5.5921, 9.0509]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d006"
    class: closed_room
    position: [-8.1013, 3.2383]
    door:
      jamb_a: [-8.5606, 3.2383]
      jamb_b: [-7.642, 3.2383]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d007"
    class: open_room
    position: [-3.0214, 3.2383]
    door:
      jamb_a: [-3.4853, 3.2383]
      jamb_b: [-2.5574, 3.2383]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 88
  - id: "d008"
    class: closed_room
    position: [-10.0678, -3.3852]
    door:
      jamb_a: [-10.0678, -2.9315]
      jamb_b: [-10.0678, -3.8389]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d009"
    class: closed_room
    position: [-11.8363, 0.1502]
    door:
      jamb_a: [-11.8363, 0.6718]
      jamb_b: [-11.8363, -0.3714]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d010"
    class: closed_room
    position: [-11.8363, -2.4493]
    door:
      jamb_a: [-11.8363, -1.8811]
      jamb_b: [-11.8363, -3.0175]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d011"
    class: closed_room
    position: [18.6869, 1.1584]
    door:
      jamb_a: [18.6869, 1.5832]
      jamb_b: [18.6869, 0.7336]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d012"
    class: closed_room
    position: [16.9275, 9.8258]
    door:
      jamb_a: [16.9275, 9.3683]
      jamb_b: [16.9275, 10.2832]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d013"
    class: closed_room
    position: [18.6869, 7.1838]
    door:
      jamb_a: [18.6869, 6.7573]
      jamb_b: [18.6869, 7.6102]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d014"
    class: closed_room
    position: [18.6869, 11.4964]
    door:
      jamb_a: [18.6869, 11.0576]
      jamb_b: [18.6869, 11.9351]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d015"
    class: closed_room
    position: [-10.0678, -8.8747]
    door:
      jamb_a: [-10.0678, -8.4253]
      jamb_b: [-10.0678, -9.3241]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d016"
    class: open_room
    position: [-10.0678, -15.879]
    door:
      jamb_a: [-10.0678, -15.3645]
      jamb_b: [-10.0678, -16.3934]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 80.7
  - id: "d017"
    class: open_room
    position: [-11.8363, -12.1698]
    door:
      jamb_a: [-11.8363, -11.58]
      jamb_b: [-11.8363, -12.7596]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 83.1
  - id: "d018"
    class: closed_room
    position: [-11.8363, -14.5072]
    door:
      jamb_a: [-11.8363, -14.0496]
      jamb_b: [-11.8363, -14.9647]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d019"
    class: open_room
    position: [-4.2211, -18.4249]
    door:
      jamb_a: [-4.6917, -18.4249]
      jamb_b: [-3.7505, -18.4249]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 87.5
  - id: "d020"
    class: closed_room
    position: [-8.3008, -20.1791]
    door:
      jamb_a: [-8.7703, -20.1791]
      jamb_b: [-7.8312, -20.1791]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d021"
    class: open_room
    position: [-13.9081, -20.1791]
    door:
      jamb_a: [-13.4632, -20.1791]
      jamb_b: [-14.353, -20.1791]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d022"
    class: open_room
    position: [-18.7577, -20.1791]
    door:
      jamb_a: [-18.2943, -20.1791]
      jamb_b: [-19.2211, -20.1791]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 53.9
  - id: "d023"
    class: closed_room
    position: [2.5092, 5.0665]
    door:
      jamb_a: [2.0149, 5.0665]
      jamb_b: [3.0034, 5.0665]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d024"
    class: closed_room
    position: [5.6236, 5.0665]
    door:
      jamb_a: [5.1131, 5.0665]
      jamb_b: [6.1342, 5.0665]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d025"
    class: closed_room
    position: [7.9938, 5.0665]
    door:
      jamb_a: [7.4242, 5.0665]
      jamb_b: [8.5633, 5.0665]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d026"
    class: closed_room
    position: [4.6147, 3.2383]
    door:
      jamb_a: [4.1619, 3.2383]
      jamb_b: [5.0675, 3.2383]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d027"
    class: open_room
    position: [9.0841, 3.2383]
    door:
      jamb_a: [8.6294, 3.2383]
      jamb_b: [9.5388, 3.2383]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d028"
    class: open_room
    position: [11.3344, 3.2383]
    door:
      jamb_a: [10.8288, 3.2383]
      jamb_b: [11.84, 3.2383]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 32.2
  - id: "d029"
    class: closed_room
    position: [15.4168, 3.2383]
    door:
      jamb_a: [14.9506, 3.2383]
      jamb_b: [15.8829, 3.2383]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d030"
    class: open_room
    position: [-1.5812, 14.4065]
    door:
      jamb_a: [-1.5812, 13.9338]
      jamb_b: [-1.5812, 14.8792]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d031"
    class: open_room
    position: [0.1845, 13.0062]
    door:
      jamb_a: [0.1845, 12.5427]
      jamb_b: [0.1845, 13.4696]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 86.3
  - id: "d032"
    class: closed_room
    position: [0.1845, 15.6534]
    door:
      jamb_a: [0.1845, 15.2178]
      jamb_b: [0.1845, 16.089]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d033"
    class: closed_room
    position: [2.0803, 14.1146]
    door:
      jamb_a: [1.648, 14.1146]
      jamb_b: [2.5126, 14.1146]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d034"
    class: closed_room
    position: [-24.7216, -8.2596]
    door:
      jamb_a: [-24.7216, -7.79]
      jamb_b: [-24.7216, -8.7292]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d035"
    class: open_room
    position: [-24.7216, -11.5235]
    door:
      jamb_a: [-24.7216, -11.0722]
      jamb_b: [-24.7216, -11.9747]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 70.4
  - id: "d036"
    class: closed_room
    position: [-26.7864, -8.5651]
    door:
      jamb_a: [-26.7864, -8.1195]
      jamb_b: [-26.7864, -9.0107]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d037"
    class: closed_room
    position: [21.944, 14.7823]
    door:
      jamb_a: [21.377, 14.7823]
      jamb_b: [22.5111, 14.7823]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d038"
    class: open_room
    position: [12.0112, 14.7823]
    door:
      jamb_a: [12.5127, 14.7823]
      jamb_b: [11.5096, 14.7823]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d039"
    class: closed_room
    position: [14.2782, 14.7823]
    door:
      jamb_a: [14.7457, 14.7823]
      jamb_b: [13.8107, 14.7823]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d040"
    class: closed_room
    position: [5.0268, -3.0597]
    door:
      jamb_a: [5.0268, -3.5291]
      jamb_b: [5.0268, -2.5902]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d041"
    class: closed_room
    position: [7.7214, -1.7126]
    door:
      jamb_a: [7.7214, -2.2988]
      jamb_b: [7.7214, -1.1264]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d042"
    class: closed_room
    position: [-21.3394, -4.9993]
    door:
      jamb_a: [-20.9109, -4.9993]
      jamb_b: [-21.7678, -4.9993]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d043"
    class: closed_room
    position: [-17.8409, -13.5049]
    door:
      jamb_a: [-17.8409, -13.0349]
      jamb_b: [-17.8409, -13.9748]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d044"
    class: closed_room
    position: [2.2154, -18.4249]
    door:
      jamb_a: [1.7751, -18.4249]
      jamb_b: [2.6556, -18.4249]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d045"
    class: closed_room
    position: [3.4887, -20.1791]
    door:
      jamb_a: [3.0319, -20.1791]
      jamb_b: [3.9455, -20.1791]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d046"
    class: open_room
    position: [2.554, -10.6672]
    door:
      jamb_a: [1.9991, -10.6672]
      jamb_b: [3.1088, -10.6672]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d047"
    class: closed_room
    position: [-4.2098, -12.371]
    door:
      jamb_a: [-3.755, -12.371]
      jamb_b: [-4.6645, -12.371]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d048"
    class: closed_room
    position: [27.0252, 17.7802]
    door:
      jamb_a: [27.0252, 17.2293]
      jamb_b: [27.0252, 18.331]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d049"
    class: open_room
    position: [-2.3585, -2.488]
    door:
      jamb_a: [-2.3585, -2.9304]
      jamb_b: [-2.3585, -2.0456]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d050"
    class: open_room
    position: [-23.7619, 7.9049]
    door:
      jamb_a: [-23.7619, 7.4794]
      jamb_b: [-23.7619, 8.3303]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 37.3
  - id: "d051"
    class: open_room
    position: [-23.7619, 11.0341]
    door:
      jamb_a: [-23.7619, 10.6288]
      jamb_b: [-23.7619, 11.4393]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 74.8
  - id: "d052"
    class: open_room
    position: [-23.7619, 15.1171]
    door:
      jamb_a: [-23.7619, 14.6874]
      jamb_b: [-23.7619, 15.5468]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 81
  - id: "d053"
    class: open_room
    position: [-21.1113, 12.8956]
    door:
      jamb_a: [-21.1113, 12.3301]
      jamb_b: [-21.1113, 13.461]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d054"
    class: open_room
    position: [-21.1113, 15.9635]
    door:
      jamb_a: [-21.1113, 15.5107]
      jamb_b: [-21.1113, 16.4163]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 81.7
  - id: "d055"
    class: closed_room
    position: [18.6869, -4.4864]
    door:
      jamb_a: [18.6869, -4.0133]
      jamb_b: [18.6869, -4.9595]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d056"
    class: open_room
    position: [16.9275, -6.2481]
    door:
      jamb_a: [16.9275, -5.794]
      jamb_b: [16.9275, -6.7022]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d057"
    class: closed_room
    position: [-13.2368, 5.0665]
    door:
      jamb_a: [-13.6624, 5.0665]
      jamb_b: [-12.8111, 5.0665]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "c001"
    class: corridor
    position: [-21.2563, 4.1524]
    intersection: j001
  - id: "c002"
    class: corridor
    position: [-22.4366, 4.9215]
    intersection: j001
  - id: "c003"
    class: corridor
    position: [17.8072, 3.3833]
    intersection: j002
  - id: "c004"
    class: corridor
    position: [17.8072, 4.9215]
    intersection: j002
  - id: "c005"
    class: corridor
    position: [17.0725, 4.1524]
    intersection: j002
  - id: "c006"
    class: corridor
    position: [-10.2128, 4.1524]
    intersection: j003
  - id: "c007"
    class: corridor
    position: [-10.952, 3.3833]
    intersection: j003
  - id: "c008"
    class: corridor
    position: [-11.6913, 4.1524]
    intersection: j003
  - id: "c009"
    class: corridor
    position: [-10.952, -18.5699]
    intersection: j004
  - id: "c010"
    class: corridor
    position: [-10.2128, -19.302]
    intersection: j004
  - id: "c011"
    class: corridor
    position: [-11.6913, -19.302]
    intersection: j004
  - id: "c012"
    class: corridor
    position: [17.8072, 13.1848]
    intersection: j005
  - id: "c013"
    class: corridor
    position: [18.5419, 13.911]
    intersection: j005
  - id: "c014"
    class: corridor
    position: [17.0725, 13.911]
    intersection: j005
  - id: "c015"
    class: corridor
    position: [-10.952, -5.1443]
    intersection: j006
  - id: "c016"
    class: corridor
    position: [-10.952, -6.5734]
    intersection: j006
  - id: "c017"
    class: corridor
    position: [-10.2128, -5.8588]
    intersection: j006
  - id: "c018"
    class: corridor
    position: [-11.6913, -5.8588]
    intersection: j006
  - id: "c019"
    class: corridor
    position: [6.3741, -5.1443]
    intersection: j007
  - id: "c020"
    class: corridor
    position: [5.1718, -5.8588]
    intersection: j007
  - id: "c021"
    class: corridor
    position: [-25.754, -6.5734]
    intersection: j008
  - id: "c022"
    class: corridor
    position: [-24.8666, -5.8588]
    intersection: j008
  - id: "c023"
    class: corridor
    position: [-1.4362, 4.1524]
    intersection: j009
  - id: "c024"
    class: corridor
    position: [0.0395, 4.1524]
    intersection: j009
  - id: "c025"
    class: corridor
    position: [-0.6983, 4.9215]
    intersection: j009
  - id: "c026"
    class: corridor
    position: [25.4318, 13.911]
    intersection: j010
  - id: "c027"
    class: corridor
    position: [26.156, 14.6373]
    intersection: j010
  - id: "c028"
    class: corridor
    position: [26.156, 13.1848]
    intersection: j010
  - id: "c029"
    class: corridor
    position: [-16.2696, -5.8588]
    intersection: j011
  - id: "c030"
    class: corridor
    position: [-17.6959, -5.8588]
    intersection: j011
  - id: "c031"
    class: corridor
    position: [-16.9827, -6.5734]
    intersection: j011
  - id: "c032"
    class: corridor
    position: [-1.9823, -19.302]
    intersection: j012
  - id: "c033"
    class: corridor
    position: [-0.5566, -19.302]
    intersection: j012
  - id: "c034"
    class: corridor
    position: [-1.2695, -18.5699]
    intersection: j012
  - id: "c035"
    class: corridor
    position: [-1.2695, -12.226]
    intersection: j013
  - id: "c036"
    class: corridor
    position: [-0.5566, -11.5191]
    intersection: j013
  - id: "c037"
    class: corridor
    position: [-1.9823, -11.5191]
    intersection: j013
  - id: "c038"
    class: corridor
    position: [-3.9232, -5.8588]
    intersection: j014
  - id: "c039"
    class: corridor
    position: [-2.5035, -5.8588]
    intersection: j014
  - id: "c040"
    class: corridor
    position: [-3.2133, -5.1443]
    intersection: j014
  - id: "c041"
    class: corridor
    position: [17.8072, -0.3784]
    intersection: j015
  - id: "c042"
    class: corridor
    position: [17.8072, -1.8038]
    intersection: j015
  - id: "c043"
    class: corridor
    position: [17.0725, -1.0911]
    intersection: j015
  - id: "c044"
    class: corridor
    position: [-17.052, 4.1524]
    intersection: j016
  - id: "c045"
    class: corridor
    position: [-15.5611, 4.1524]
    intersection: j016
  - id: "c046"
    class: corridor
    position: [-16.3065, 3.3833]
    intersection: j016
regions:
  - split: train
    polygon: [[-9.184, -24], [31, -24], [31, 21.55], [-9.184, 21.55]]
  - split: test
    polygon: [[-31, -24], [-9.184, -24], [-9.184, 21.55], [-31, 21.55]]
