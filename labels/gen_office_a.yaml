# navfeat labels (format: docs/labels.md). Positions in metres, map frame.
version: 1
map: ../maps/gen_office_a.yaml
split: train
features:
  - id: "d001"
    class: closed_room
    position: [-13.3849, -17.0271]
    door:
      jamb_a: [-13.8204, -17.0271]
      jamb_b: [-12.9494, -17.0271]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d002"
    class: open_room
    position: [-7.8896500000000005, -17.0271]
    door:
      jamb_a: [-8.3259, -17.0271]
      jamb_b: [-7.4534, -17.0271]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d003"
    class: closed_room
    position: [-4.4558, -17.0271]
    door:
      jamb_a: [-4.9264, -17.0271]
      jamb_b: [-3.9852, -17.0271]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d004"
    class: open_room
    position: [-0.5941000000000001, -17.0271]
    door:
      jamb_a: [-1.1442, -17.0271]
      jamb_b: [-0.044, -17.0271]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 65.9
  - id: "d005"
    class: closed_room
    position: [4.84175, -17.0271]
    door:
      jamb_a: [4.3905, -17.0271]
      jamb_b: [5.293, -17.0271]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d006"
    class: closed_room
    position: [1.7568, -14.4773]
    door:
      jamb_a: [1.7568, -15.0199]
      jamb_b: [1.7568, -13.9347]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d007"
    class: closed_room
    position: [6.965199999999999, -17.0271]
    door:
      jamb_a: [6.503, -17.0271]
      jamb_b: [7.4274, -17.0271]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d008"
    class: open_room
    position: [10.329049999999999, -17.0271]
    door:
      jamb_a: [9.8987, -17.0271]
      jamb_b: [10.7594, -17.0271]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d009"
    class: closed_room
    position: [13.706900000000001, -17.0271]
    door:
      jamb_a: [13.2508, -17.0271]
      jamb_b: [14.163, -17.0271]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d010"
    class: closed_room
    position: [18.891550000000002, -17.0271]
    door:
      jamb_a: [18.4585, -17.0271]
      jamb_b: [19.3246, -17.0271]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d011"
    class: open_room
    position: [12.0985, -15.633700000000001]
    door:
      jamb_a: [12.0985, -16.113]
      jamb_b: [12.0985, -15.1544]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 61.9
  - id: "d012"
    class: closed_room
    position: [-17.44315, -18.9097]
    door:
      jamb_a: [-17.9101, -18.9097]
      jamb_b: [-16.9762, -18.9097]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d013"
    class: open_room
    position: [-11.35065, -18.9097]
    door:
      jamb_a: [-11.807, -18.9097]
      jamb_b: [-10.8943, -18.9097]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 83
  - id: "d014"
    class: closed_room
    position: [-6.225149999999999, -18.9097]
    door:
      jamb_a: [-6.7917, -18.9097]
      jamb_b: [-5.6586, -18.9097]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d015"
    class: open_room
    position: [0.5953, -18.9097]
    door:
      jamb_a: [0.1324, -18.9097]
      jamb_b: [1.0582, -18.9097]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 90
  - id: "d016"
    class: closed_room
    position: [3.7065, -18.9097]
    door:
      jamb_a: [3.2656, -18.9097]
      jamb_b: [4.1474, -18.9097]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d017"
    class: closed_room
    position: [9.00355, -18.9097]
    door:
      jamb_a: [8.5736, -18.9097]
      jamb_b: [9.4335, -18.9097]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d018"
    class: open_room
    position: [12.67375, -18.9097]
    door:
      jamb_a: [12.2129, -18.9097]
      jamb_b: [13.1346, -18.9097]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d019"
    class: open_room
    position: [15.25225, -18.9097]
    door:
      jamb_a: [14.7338, -18.9097]
      jamb_b: [15.7707, -18.9097]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 90.1
  - id: "d020"
    class: closed_room
    position: [13.7396, -21.011699999999998]
    door:
      jamb_a: [13.7396, -20.5533]
      jamb_b: [13.7396, -21.4701]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d021"
    class: closed_room
    position: [17.72385, -18.9097]
    door:
      jamb_a: [17.2698, -18.9097]
      jamb_b: [18.1779, -18.9097]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d022"
    class: open_room
    position: [21.2772, -8.636]
    door:
      jamb_a: [21.2772, -9.0909]
      jamb_b: [21.2772, -8.1811]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 97.6
  - id: "d023"
    class: closed_room
    position: [21.2772, 0.006249999999999978]
    door:
      jamb_a: [21.2772, -0.4383]
      jamb_b: [21.2772, 0.4508]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d024"
    class: closed_room
    position: [21.2772, 2.26185]
    door:
      jamb_a: [21.2772, 1.788]
      jamb_b: [21.2772, 2.7357]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d025"
    class: open_room
    position: [19.2984, 1.0558]
    door:
      jamb_a: [19.746, 1.0558]
      jamb_b: [18.8508, 1.0558]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 84.7
  - id: "d026"
    class: open_room
    position: [21.2772, 5.8636]
    door:
      jamb_a: [21.2772, 5.4229]
      jamb_b: [21.2772, 6.3043]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 146.9
  - id: "d027"
    class: closed_room
    position: [23.1598, -13.6668]
    door:
      jamb_a: [23.1598, -14.2307]
      jamb_b: [23.1598, -13.1029]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d028"
    class: closed_room
    position: [23.1598, -11.0329]
    door:
      jamb_a: [23.1598, -11.5075]
      jamb_b: [23.1598, -10.5583]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d029"
    class: closed_room
    position: [23.1598, -3.78885]
    door:
      jamb_a: [23.1598, -4.2335]
      jamb_b: [23.1598, -3.3442]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d030"
    class: open_room
    position: [23.1598, -1.5018]
    door:
      jamb_a: [23.1598, -1.9412]
      jamb_b: [23.1598, -1.0624]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d031"
    class: closed_room
    position: [23.1598, 4.58015]
    door:
      jamb_a: [23.1598, 4.0589]
      jamb_b: [23.1598, 5.1014]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d032"
    class: closed_room
    position: [23.1598, 8.1088]
    door:
      jamb_a: [23.1598, 7.5316]
      jamb_b: [23.1598, 8.686]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d033"
    class: closed_room
    position: [18.03885, 16.1791]
    door:
      jamb_a: [18.6221, 16.1791]
      jamb_b: [17.4556, 16.1791]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d034"
    class: open_room
    position: [15.4089, 16.1791]
    door:
      jamb_a: [15.8499, 16.1791]
      jamb_b: [14.9679, 16.1791]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d035"
    class: closed_room
    position: [5.4297, 16.1791]
    door:
      jamb_a: [5.9992, 16.1791]
      jamb_b: [4.8602, 16.1791]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d036"
    class: closed_room
    position: [1.6699, 16.1791]
    door:
      jamb_a: [2.1271, 16.1791]
      jamb_b: [1.2127, 16.1791]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d037"
    class: closed_room
    position: [-1.18275, 16.1791]
    door:
      jamb_a: [-0.5855, 16.1791]
      jamb_b: [-1.78, 16.1791]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d038"
    class: closed_room
    position: [-4.28495, 16.1791]
    door:
      jamb_a: [-3.8349, 16.1791]
      jamb_b: [-4.735, 16.1791]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d039"
    class: closed_room
    position: [-8.38465, 16.1791]
    door:
      jamb_a: [-7.946, 16.1791]
      jamb_b: [-8.8233, 16.1791]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d040"
    class: closed_room
    position: [-12.88795, 16.1791]
    door:
      jamb_a: [-12.3192, 16.1791]
      jamb_b: [-13.4567, 16.1791]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d041"
    class: closed_room
    position: [-16.381999999999998, 16.1791]
    door:
      jamb_a: [-15.9769, 16.1791]
      jamb_b: [-16.7871, 16.1791]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d042"
    class: open_room
    position: [-15.0538, 13.856000000000002]
    door:
      jamb_a: [-15.0538, 14.4273]
      jamb_b: [-15.0538, 13.2847]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 118.9
  - id: "d043"
    class: open_room
    position: [19.52025, 18.0617]
    door:
      jamb_a: [19.9765, 18.0617]
      jamb_b: [19.064, 18.0617]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d044"
    class: closed_room
    position: [14.39595, 18.0617]
    door:
      jamb_a: [14.9507, 18.0617]
      jamb_b: [13.8412, 18.0617]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d045"
    class: closed_room
    position: [16.3156, 19.90875]
    door:
      jamb_a: [16.3156, 19.4764]
      jamb_b: [16.3156, 20.3411]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d046"
    class: closed_room
    position: [11.733450000000001, 18.0617]
    door:
      jamb_a: [12.1895, 18.0617]
      jamb_b: [11.2774, 18.0617]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d047"
    class: open_room
    position: [6.5459, 18.0617]
    door:
      jamb_a: [7.0728, 18.0617]
      jamb_b: [6.019, 18.0617]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 155.2
  - id: "d048"
    class: open_room
    position: [8.86065, 18.0617]
    door:
      jamb_a: [9.3341, 18.0617]
      jamb_b: [8.3872, 18.0617]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 34.3
  - id: "d049"
    class: closed_room
    position: [0.12369999999999998, 18.0617]
    door:
      jamb_a: [0.568, 18.0617]
      jamb_b: [-0.3206, 18.0617]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d050"
    class: closed_room
    position: [-2.9337999999999997, 18.0617]
    door:
      jamb_a: [-2.4762, 18.0617]
      jamb_b: [-3.3914, 18.0617]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d051"
    class: closed_room
    position: [-6.7729, 18.0617]
    door:
      jamb_a: [-6.3396, 18.0617]
      jamb_b: [-7.2062, 18.0617]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d052"
    class: closed_room
    position: [-10.27845, 18.0617]
    door:
      jamb_a: [-9.8174, 18.0617]
      jamb_b: [-10.7395, 18.0617]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d053"
    class: closed_room
    position: [-14.1602, 18.0617]
    door:
      jamb_a: [-13.631, 18.0617]
      jamb_b: [-14.6894, 18.0617]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d054"
    class: closed_room
    position: [-17.351599999999998, 18.0617]
    door:
      jamb_a: [-16.9024, 18.0617]
      jamb_b: [-17.8008, 18.0617]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d055"
    class: open_room
    position: [-19.0063, 9.49285]
    door:
      jamb_a: [-19.0063, 9.9863]
      jamb_b: [-19.0063, 8.9994]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d056"
    class: closed_room
    position: [-19.0063, 3.3597]
    door:
      jamb_a: [-19.0063, 3.8423]
      jamb_b: [-19.0063, 2.8771]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d057"
    class: closed_room
    position: [-19.0063, -1.7111]
    door:
      jamb_a: [-19.0063, -1.2633]
      jamb_b: [-19.0063, -2.1589]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d058"
    class: closed_room
    position: [-19.0063, -7.450799999999999]
    door:
      jamb_a: [-19.0063, -7.0116]
      jamb_b: [-19.0063, -7.89]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d059"
    class: closed_room
    position: [-19.0063, -11.64375]
    door:
      jamb_a: [-19.0063, -11.2077]
      jamb_b: [-19.0063, -12.0798]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d060"
    class: closed_room
    position: [-20.8889, 13.84605]
    door:
      jamb_a: [-20.8889, 14.3704]
      jamb_b: [-20.8889, 13.3217]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d061"
    class: closed_room
    position: [-20.8889, 8.700949999999999]
    door:
      jamb_a: [-20.8889, 9.1314]
      jamb_b: [-20.8889, 8.2705]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d062"
    class: closed_room
    position: [-20.8889, 2.4078]
    door:
      jamb_a: [-20.8889, 2.8235]
      jamb_b: [-20.8889, 1.9921]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d063"
    class: closed_room
    position: [-20.8889, -0.062450000000000006]
    door:
      jamb_a: [-20.8889, 0.3931]
      jamb_b: [-20.8889, -0.518]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d064"
    class: closed_room
    position: [-20.8889, -3.72755]
    door:
      jamb_a: [-20.8889, -3.2693]
      jamb_b: [-20.8889, -4.1858]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d065"
    class: open_room
    position: [-22.22765, -2.1102]
    door:
      jamb_a: [-21.7818, -2.1102]
      jamb_b: [-22.6735, -2.1102]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 106.7
  - id: "d066"
    class: closed_room
    position: [-20.8889, -6.028499999999999]
    door:
      jamb_a: [-20.8889, -5.4303]
      jamb_b: [-20.8889, -6.6267]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d067"
    class: open_room
    position: [-20.8889, -10.13035]
    door:
      jamb_a: [-20.8889, -9.6392]
      jamb_b: [-20.8889, -10.6215]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 72.2
  - id: "d068"
    class: closed_room
    position: [-20.8889, -14.10705]
    door:
      jamb_a: [-20.8889, -13.6566]
      jamb_b: [-20.8889, -14.5575]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d069"
    class: closed_room
    position: [23.1598, 13.34]
    door:
      jamb_a: [23.1598, 12.7902]
      jamb_b: [23.1598, 13.8898]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d070"
    class: closed_room
    position: [4.3154, 8.03105]
    door:
      jamb_a: [4.3154, 8.4719]
      jamb_b: [4.3154, 7.5902]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d071"
    class: closed_room
    position: [4.3154, 2.10485]
    door:
      jamb_a: [4.3154, 2.6034]
      jamb_b: [4.3154, 1.6063]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d072"
    class: closed_room
    position: [1.263, 4.7415]
    door:
      jamb_a: [1.263, 5.2102]
      jamb_b: [1.263, 4.2728]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d073"
    class: closed_room
    position: [4.3154, -5.414899999999999]
    door:
      jamb_a: [4.3154, -4.9166]
      jamb_b: [4.3154, -5.9132]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d074"
    class: closed_room
    position: [1.263, -5.45475]
    door:
      jamb_a: [1.263, -5.0275]
      jamb_b: [1.263, -5.882]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d075"
    class: open_room
    position: [-5.67595, -2.4502]
    door:
      jamb_a: [-5.2169, -2.4502]
      jamb_b: [-6.135, -2.4502]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d076"
    class: closed_room
    position: [-7.2811, -0.076]
    door:
      jamb_a: [-6.8198, -0.076]
      jamb_b: [-7.7424, -0.076]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d077"
    class: open_room
    position: [10.22005, -0.076]
    door:
      jamb_a: [9.7725, -0.076]
      jamb_b: [10.6676, -0.076]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 99.3
  - id: "d078"
    class: open_room
    position: [13.6875, -8.2085]
    door:
      jamb_a: [13.6875, -7.7479]
      jamb_b: [13.6875, -8.6691]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 73
  - id: "d079"
    class: closed_room
    position: [13.6875, -4.0557]
    door:
      jamb_a: [13.6875, -3.5915]
      jamb_b: [13.6875, -4.5199]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d080"
    class: closed_room
    position: [9.5374, -10.1048]
    door:
      jamb_a: [10.0031, -10.1048]
      jamb_b: [9.0717, -10.1048]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d081"
    class: open_room
    position: [-9.7432, -8.31615]
    door:
      jamb_a: [-9.7432, -7.8427]
      jamb_b: [-9.7432, -8.7896]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 81
  - id: "c001"
    class: corridor
    position: [-19.1113, -17.9684]
    intersection: j001
  - id: "c002"
    class: corridor
    position: [-19.9476, -17.1321]
    intersection: j001
  - id: "c003"
    class: corridor
    position: [21.3822, -17.9684]
    intersection: j002
  - id: "c004"
    class: corridor
    position: [22.2185, -17.1321]
    intersection: j002
  - id: "c005"
    class: corridor
    position: [21.3822, 17.1204]
    intersection: j003
  - id: "c006"
    class: corridor
    position: [22.2185, 16.2841]
    intersection: j003
  - id: "c007"
    class: corridor
    position: [-19.1113, 17.1204]
    intersection: j004
  - id: "c008"
    class: corridor
    position: [-19.9476, 16.2841]
    intersection: j004
  - id: "c009"
    class: corridor
    position: [22.2185, 9.7386]
    intersection: j005
  - id: "c010"
    class: corridor
    position: [22.2185, 11.3261]
    intersection: j005
  - id: "c011"
    class: corridor
    position: [21.3822, 10.5323]
    intersection: j005
  - id: "c012"
    class: corridor
    position: [2.7892, 9.7386]
    intersection: j006
  - id: "c013"
    class: corridor
    position: [4.2104, 10.5323]
    intersection: j006
  - id: "c014"
    class: corridor
    position: [2.7892, -0.181]
    intersection: j007
  - id: "c015"
    class: corridor
    position: [2.7892, -2.3452]
    intersection: j007
  - id: "c016"
    class: corridor
    position: [1.368, -1.2631]
    intersection: j007
  - id: "c017"
    class: corridor
    position: [4.2104, -1.2631]
    intersection: j007
  - id: "c018"
    class: corridor
    position: [-9.8482, -1.2631]
    intersection: j008
  - id: "c019"
    class: corridor
    position: [-11.0384, -2.3452]
    intersection: j008
  - id: "c020"
    class: corridor
    position: [12.0909, -1.2631]
    intersection: j009
  - id: "c021"
    class: corridor
    position: [12.8367, -2.3452]
    intersection: j009
  - id: "c022"
    class: corridor
    position: [12.8367, -10.2098]
    intersection: j010
  - id: "c023"
    class: corridor
    position: [12.0909, -10.9398]
    intersection: j010
  - id: "c024"
    class: corridor
    position: [13.5825, -10.9398]
    intersection: j010
  - id: "c025"
    class: corridor
    position: [-11.0384, -9.7996]
    intersection: j011
  - id: "c026"
    class: corridor
    position: [-9.8482, -10.9647]
    intersection: j011
  - id: "c027"
    class: corridor
    position: [13.4359, 10.5323]
    intersection: j012
  - id: "c028"
    class: corridor
    position: [11.8999, 10.5323]
    intersection: j012
  - id: "c029"
    class: corridor
    position: [12.6679, 9.7386]
    intersection: j012
