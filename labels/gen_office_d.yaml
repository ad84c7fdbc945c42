# navfeat labels (format: docs/labels.md). Positions in metres, map frame.
version: 1
map: ../maps/gen_office_d.yaml
features:
  - id: "d001"
    class: open_room
    position: [-15.31285, -11.2743]
    door:
      jamb_a: [-15.7488, -11.2743]
      jamb_b: [-14.8769, -11.2743]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 101.5
  - id: "d002"
    class: closed_room
    position: [-12.1844, -11.2743]
    door:
      jamb_a: [-12.7384, -11.2743]
      jamb_b: [-11.6304, -11.2743]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d003"
    class: closed_room
    position: [-8.2619, -11.2743]
    door:
      jamb_a: [-8.853, -11.2743]
      jamb_b: [-7.6708, -11.2743]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d004"
    class: closed_room
    position: [-3.7699, -11.2743]
    door:
      jamb_a: [-4.2033, -11.2743]
      jamb_b: [-3.3365, -11.2743]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d005"
    class: closed_room
    position: [-6.851649999999999, -12.9938]
    door:
      jamb_a: [-7.2744, -12.9938]
      jamb_b: [-6.4289, -12.9938]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d006"
    class: open_room
    position: [-2.32655, -12.9938]
    door:
      jamb_a: [-2.7934, -12.9938]
      jamb_b: [-1.8597, -12.9938]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d007"
    class: closed_room
    position: [18.9398, -9.41675]
    door:
      jamb_a: [18.9398, -9.8591]
      jamb_b: [18.9398, -8.9744]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d008"
    class: closed_room
    position: [20.6594, -7.35485]
    door:
      jamb_a: [20.6594, -7.9472]
      jamb_b: [20.6594, -6.7625]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d009"
    class: closed_room
    position: [17.0524, 17.4067]
    door:
      jamb_a: [17.609, 17.4067]
      jamb_b: [16.4958, 17.4067]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d010"
    class: closed_room
    position: [13.8314, 17.4067]
    door:
      jamb_a: [14.2584, 17.4067]
      jamb_b: [13.4044, 17.4067]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d011"
    class: closed_room
    position: [14.8634, 14.176549999999999]
    door:
      jamb_a: [14.8634, 14.6473]
      jamb_b: [14.8634, 13.7058]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d012"
    class: closed_room
    position: [10.5531, 17.4067]
    door:
      jamb_a: [11.01, 17.4067]
      jamb_b: [10.0962, 17.4067]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d013"
    class: open_room
    position: [5.5043500000000005, 17.4067]
    door:
      jamb_a: [5.9343, 17.4067]
      jamb_b: [5.0744, 17.4067]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 123.2
  - id: "d014"
    class: closed_room
    position: [6.5393, 15.5641]
    door:
      jamb_a: [6.5393, 15.9964]
      jamb_b: [6.5393, 15.1318]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d015"
    class: closed_room
    position: [0.2993, 17.4067]
    door:
      jamb_a: [0.7716, 17.4067]
      jamb_b: [-0.173, 17.4067]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d016"
    class: closed_room
    position: [-1.84335, 17.4067]
    door:
      jamb_a: [-1.4026, 17.4067]
      jamb_b: [-2.2841, 17.4067]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d017"
    class: closed_room
    position: [-5.522, 17.4067]
    door:
      jamb_a: [-5.0678, 17.4067]
      jamb_b: [-5.9762, 17.4067]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d018"
    class: closed_room
    position: [15.627699999999999, 19.1262]
    door:
      jamb_a: [16.0632, 19.1262]
      jamb_b: [15.1922, 19.1262]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d019"
    class: closed_room
    position: [4.0168, 19.1262]
    door:
      jamb_a: [4.452, 19.1262]
      jamb_b: [3.5816, 19.1262]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d020"
    class: closed_room
    position: [1.8003, 19.1262]
    door:
      jamb_a: [2.3716, 19.1262]
      jamb_b: [1.229, 19.1262]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d021"
    class: closed_room
    position: [-3.4332000000000003, 19.1262]
    door:
      jamb_a: [-3.0081, 19.1262]
      jamb_b: [-3.8583, 19.1262]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d022"
    class: open_room
    position: [-16.9886, 9.825199999999999]
    door:
      jamb_a: [-16.9886, 10.4149]
      jamb_b: [-16.9886, 9.2355]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d023"
    class: open_room
    position: [-18.7082, 15.716750000000001]
    door:
      jamb_a: [-18.7082, 16.1324]
      jamb_b: [-18.7082, 15.3011]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 129.6
  - id: "d024"
    class: open_room
    position: [-18.7082, 11.7136]
    door:
      jamb_a: [-18.7082, 12.138]
      jamb_b: [-18.7082, 11.2892]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d025"
    class: open_room
    position: [-20.8253, 12.743]
    door:
      jamb_a: [-20.2999, 12.743]
      jamb_b: [-21.3507, 12.743]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 59.8
  - id: "d026"
    class: open_room
    position: [9.261299999999999, -11.2743]
    door:
      jamb_a: [8.8105, -11.2743]
      jamb_b: [9.7121, -11.2743]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 166.8
  - id: "d027"
    class: open_room
    position: [12.608450000000001, -11.2743]
    door:
      jamb_a: [12.0844, -11.2743]
      jamb_b: [13.1325, -11.2743]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 109.6
  - id: "d028"
    class: closed_room
    position: [10.5288, -12.9938]
    door:
      jamb_a: [10.0611, -12.9938]
      jamb_b: [10.9965, -12.9938]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d029"
    class: closed_room
    position: [16.240949999999998, -12.9938]
    door:
      jamb_a: [15.672, -12.9938]
      jamb_b: [16.8099, -12.9938]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d030"
    class: closed_room
    position: [5.9525, -14.73755]
    door:
      jamb_a: [5.9525, -14.3]
      jamb_b: [5.9525, -15.1751]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d031"
    class: closed_room
    position: [3.9858000000000002, -20.5466]
    door:
      jamb_a: [4.4745, -20.5466]
      jamb_b: [3.4971, -20.5466]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d032"
    class: closed_room
    position: [0.89545, -20.5466]
    door:
      jamb_a: [1.3527, -20.5466]
      jamb_b: [0.4382, -20.5466]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d033"
    class: open_room
    position: [-10.57275, 19.1262]
    door:
      jamb_a: [-9.9866, 19.1262]
      jamb_b: [-11.1589, 19.1262]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 152.1
  - id: "d034"
    class: closed_room
    position: [-15.6319, 19.1262]
    door:
      jamb_a: [-15.2116, 19.1262]
      jamb_b: [-16.0522, 19.1262]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d035"
    class: open_room
    position: [-6.9244, 11.15205]
    door:
      jamb_a: [-6.9244, 11.736]
      jamb_b: [-6.9244, 10.5681]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d036"
    class: closed_room
    position: [18.9398, -1.1533]
    door:
      jamb_a: [18.9398, -1.601]
      jamb_b: [18.9398, -0.7056]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d037"
    class: closed_room
    position: [18.9398, 2.3493]
    door:
      jamb_a: [18.9398, 1.9241]
      jamb_b: [18.9398, 2.7745]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d038"
    class: closed_room
    position: [20.6594, -0.03879999999999997]
    door:
      jamb_a: [20.6594, -0.471]
      jamb_b: [20.6594, 0.3934]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d039"
    class: closed_room
    position: [20.6594, 3.87495]
    door:
      jamb_a: [20.6594, 3.4339]
      jamb_b: [20.6594, 4.316]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d040"
    class: closed_room
    position: [20.6594, 9.975950000000001]
    door:
      jamb_a: [20.6594, 9.5573]
      jamb_b: [20.6594, 10.3946]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d041"
    class: closed_room
    position: [20.6594, 12.58665]
    door:
      jamb_a: [20.6594, 12.1614]
      jamb_b: [20.6594, 13.0119]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d042"
    class: open_room
    position: [22.70265, 10.9996]
    door:
      jamb_a: [22.2536, 10.9996]
      jamb_b: [23.1517, 10.9996]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 115.2
  - id: "d043"
    class: open_room
    position: [20.6594, 14.957699999999999]
    door:
      jamb_a: [20.6594, 14.4898]
      jamb_b: [20.6594, 15.4256]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 160.3
  - id: "d044"
    class: closed_room
    position: [9.5403, -4.1826]
    door:
      jamb_a: [10.0825, -4.1826]
      jamb_b: [8.9981, -4.1826]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d045"
    class: closed_room
    position: [13.8989, 3.8088]
    door:
      jamb_a: [13.8989, 3.3742]
      jamb_b: [13.8989, 4.2434]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d046"
    class: closed_room
    position: [12.311, 9.203]
    door:
      jamb_a: [12.7704, 9.203]
      jamb_b: [11.8516, 9.203]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d047"
    class: closed_room
    position: [3.8244000000000002, -11.2743]
    door:
      jamb_a: [3.2823, -11.2743]
      jamb_b: [4.3665, -11.2743]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d048"
    class: closed_room
    position: [-0.42705000000000004, -7.451549999999999]
    door:
      jamb_a: [-0.1911, -7.919]
      jamb_b: [-0.663, -6.9841]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d049"
    class: open_room
    position: [-2.21365, -3.9116]
    door:
      jamb_a: [-1.9442, -4.4455]
      jamb_b: [-2.4831, -3.3777]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 127.4
  - id: "d050"
    class: open_room
    position: [0.52895, -4.3902]
    door:
      jamb_a: [0.1105, -4.6014]
      jamb_b: [0.9474, -4.179]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 56.3
  - id: "d051"
    class: closed_room
    position: [-16.9886, 0.00824999999999998]
    door:
      jamb_a: [-16.9886, 0.5544]
      jamb_b: [-16.9886, -0.5379]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d052"
    class: closed_room
    position: [-16.9886, 2.158]
    door:
      jamb_a: [-16.9886, 2.6319]
      jamb_b: [-16.9886, 1.6841]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d053"
    class: open_room
    position: [-16.9886, -4.7709]
    door:
      jamb_a: [-16.9886, -4.277]
      jamb_b: [-16.9886, -5.2648]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 91
  - id: "d054"
    class: closed_room
    position: [-18.7082, -2.308]
    door:
      jamb_a: [-18.7082, -1.8753]
      jamb_b: [-18.7082, -2.7407]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d055"
    class: closed_room
    position: [-18.7082, -8.10505]
    door:
      jamb_a: [-18.7082, -7.6598]
      jamb_b: [-18.7082, -8.5503]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d056"
    class: open_room
    position: [4.6248, 1.21625]
    door:
      jamb_a: [4.6248, 0.7577]
      jamb_b: [4.6248, 1.6748]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 64.8
  - id: "d057"
    class: open_room
    position: [3.69125, 6.7724]
    door:
      jamb_a: [4.1306, 6.7724]
      jamb_b: [3.2519, 6.7724]
      hinge: a
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 169.1
  - id: "d058"
    class: closed_room
    position: [4.46265, 9.203]
    door:
      jamb_a: [4.9296, 9.203]
      jamb_b: [3.9957, 9.203]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d059"
    class: closed_room
    position: [-8.937999999999999, -0.22139999999999999]
    door:
      jamb_a: [-8.5215, -0.0112]
      jamb_b: [-9.3545, -0.4316]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d060"
    class: open_room
    position: [-24.985, 5.03205]
    door:
      jamb_a: [-24.985, 5.4689]
      jamb_b: [-24.985, 4.5952]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d061"
    class: closed_room
    position: [-24.985, -0.1478]
    door:
      jamb_a: [-24.985, 0.2871]
      jamb_b: [-24.985, -0.5827]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d062"
    class: closed_room
    position: [-24.985, -4.70295]
    door:
      jamb_a: [-24.985, -4.1355]
      jamb_b: [-24.985, -5.2704]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d063"
    class: closed_room
    position: [-24.985, -7.7551499999999995]
    door:
      jamb_a: [-24.985, -7.2997]
      jamb_b: [-24.985, -8.2106]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "c001"
    class: corridor
    position: [-17.0936, -12.134]
    intersection: j001
  - id: "c002"
    class: corridor
    position: [-17.8484, -11.3793]
    intersection: j001
  - id: "c003"
    class: corridor
    position: [19.7996, -11.3793]
    intersection: j002
  - id: "c004"
    class: corridor
    position: [19.0448, -12.134]
    intersection: j002
  - id: "c005"
    class: corridor
    position: [19.0448, 18.2665]
    intersection: j003
  - id: "c006"
    class: corridor
    position: [19.7996, 17.5117]
    intersection: j003
  - id: "c007"
    class: corridor
    position: [-17.8484, 17.5117]
    intersection: j004
  - id: "c008"
    class: corridor
    position: [-17.0936, 18.2665]
    intersection: j004
  - id: "c009"
    class: corridor
    position: [7.5454, -12.134]
    intersection: j005
  - id: "c010"
    class: corridor
    position: [6.8014, -12.8888]
    intersection: j005
  - id: "c011"
    class: corridor
    position: [6.0575, -12.134]
    intersection: j005
  - id: "c012"
    class: corridor
    position: [6.8014, -17.7809]
    intersection: j006
  - id: "c013"
    class: corridor
    position: [6.0575, -19.1112]
    intersection: j006
  - id: "c014"
    class: corridor
    position: [-7.0294, 18.2665]
    intersection: j007
  - id: "c015"
    class: corridor
    position: [-8.4525, 18.2665]
    intersection: j007
  - id: "c016"
    class: corridor
    position: [-7.741, 17.5117]
    intersection: j007
  - id: "c017"
    class: corridor
    position: [19.7996, -5.7077]
    intersection: j008
  - id: "c018"
    class: corridor
    position: [19.7996, -4.2876]
    intersection: j008
  - id: "c019"
    class: corridor
    position: [19.0448, -4.9977]
    intersection: j008
  - id: "c020"
    class: corridor
    position: [6.4021, -4.9977]
    intersection: j009
  - id: "c021"
    class: corridor
    position: [5.566, -4.2876]
    intersection: j009
  - id: "c022"
    class: corridor
    position: [15.4198, -4.9977]
    intersection: j010
  - id: "c023"
    class: corridor
    position: [14.0039, -4.9977]
    intersection: j010
  - id: "c024"
    class: corridor
    position: [14.7119, -4.2876]
    intersection: j010
  - id: "c025"
    class: corridor
    position: [14.7119, 6.8774]
    intersection: j011
  - id: "c026"
    class: corridor
    position: [14.0039, 7.9877]
    intersection: j011
  - id: "c027"
    class: corridor
    position: [-0.1911, -12.134]
    intersection: j012
  - id: "c028"
    class: corridor
    position: [1.4376, -12.134]
    intersection: j012
  - id: "c029"
    class: corridor
    position: [0.6232, -11.3793]
    intersection: j012
  - id: "c030"
    class: corridor
    position: [-4.4807, -1.2662]
    intersection: j013
  - id: "c031"
    class: corridor
    position: [-5.7687, -0.3278]
    intersection: j013
  - id: "c032"
    class: corridor
    position: [-17.8484, 8.2232]
    intersection: j014
  - id: "c033"
    class: corridor
    position: [-17.8484, 6.7182]
    intersection: j014
  - id: "c034"
    class: corridor
    position: [-18.6032, 7.4707]
    intersection: j014
  - id: "c035"
    class: corridor
    position: [-23.3147, 7.4707]
    intersection: j015
  - id: "c036"
    class: corridor
    position: [-24.0974, 6.7182]
    intersection: j015
  - id: "c037"
    class: corridor
    position: [8.0968, 7.9877]
    intersection: j016
  - id: "c038"
    class: corridor
    position: [6.1709, 7.9877]
    intersection: j016
  - id: "c039"
    class: corridor
    position: [7.1338, 9.098]
    intersection: j016
regions:
  - split: train
    polygon: [[-2.88, -24.85], [28.2, -24.85], [28.2, 25], [-2.88, 25]]
  - split: test
    polygon: [[-29, -24.85], [-2.88, -24.85], [-2.88, 25], [-29, 25]]
