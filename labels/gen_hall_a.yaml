# navfeat labels (format: docs/labels.md). Positions in metres, map frame.
version: 1
map: ../maps/gen_hall_a.yaml
split: test
features:
  - id: "d001"
    class: closed_room
    position: [-6.3713, 3.1009]
    door:
      jamb_a: [-5.9378, 3.1009]
      jamb_b: [-6.8047, 3.1009]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d002"
    class: open_room
    position: [-8.8666, 3.1009]
    door:
      jamb_a: [-8.403, 3.1009]
      jamb_b: [-9.3302, 3.1009]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 95
  - id: "d003"
    class: closed_room
    position: [-11.0422, 3.1009]
    door:
      jamb_a: [-10.5802, 3.1009]
      jamb_b: [-11.5043, 3.1009]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d004"
    class: closed_room
    position: [-19.4501, 3.1009]
    door:
      jamb_a: [-19.0212, 3.1009]
      jamb_b: [-19.8789, 3.1009]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d005"
    class: open_room
    position: [-9.9552, 0.5232]
    door:
      jamb_a: [-9.9552, 0.9919]
      jamb_b: [-9.9552, 0.0544]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 137.2
  - id: "d006"
    class: closed_room
    position: [-5.1633, 5.1408]
    door:
      jamb_a: [-4.7414, 5.1408]
      jamb_b: [-5.5852, 5.1408]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d007"
    class: open_room
    position: [-10.5326, 5.1408]
    door:
      jamb_a: [-10.0795, 5.1408]
      jamb_b: [-10.9857, 5.1408]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 170.9
  - id: "d008"
    class: open_room
    position: [-12.821, 5.1408]
    door:
      jamb_a: [-12.2357, 5.1408]
      jamb_b: [-13.4063, 5.1408]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 92
  - id: "d009"
    class: closed_room
    position: [15.3941, 5.1055]
    door:
      jamb_a: [14.8012, 5.1055]
      jamb_b: [15.987, 5.1055]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d010"
    class: closed_room
    position: [18.5502, 5.1055]
    door:
      jamb_a: [18.0021, 5.1055]
      jamb_b: [19.0983, 5.1055]
      hinge: a
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d011"
    class: open_room
    position: [16.4403, 1.1651]
    door:
      jamb_a: [16.0146, 1.1651]
      jamb_b: [16.8659, 1.1651]
      hinge: a
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 93
  - id: "d012"
    class: closed_room
    position: [19.148, 1.1651]
    door:
      jamb_a: [18.5489, 1.1651]
      jamb_b: [19.7471, 1.1651]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d013"
    class: open_room
    position: [5.9754, -6.669]
    door:
      jamb_a: [5.9754, -6.2029]
      jamb_b: [5.9754, -7.135]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 85.3
  - id: "d014"
    class: closed_room
    position: [1.7691, -2.288]
    door:
      jamb_a: [1.7691, -1.6929]
      jamb_b: [1.7691, -2.883]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d015"
    class: closed_room
    position: [1.7691, -5.2529]
    door:
      jamb_a: [1.7691, -4.8328]
      jamb_b: [1.7691, -5.6729]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d016"
    class: closed_room
    position: [0.0612, -4.2078]
    door:
      jamb_a: [0.6018, -4.2078]
      jamb_b: [-0.4794, -4.2078]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d017"
    class: open_room
    position: [6.0386, 11.3602]
    door:
      jamb_a: [6.0386, 10.7647]
      jamb_b: [6.0386, 11.9557]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 117.3
  - id: "d018"
    class: open_room
    position: [6.0386, 15.1842]
    door:
      jamb_a: [6.0386, 14.7224]
      jamb_b: [6.0386, 15.6459]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 32.2
  - id: "d019"
    class: open_room
    position: [3.8317, 14.0974]
    door:
      jamb_a: [4.281, 14.0974]
      jamb_b: [3.3825, 14.0974]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 96
  - id: "d020"
    class: closed_room
    position: [9.1202, 11.1807]
    door:
      jamb_a: [9.1202, 10.6954]
      jamb_b: [9.1202, 11.6659]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d021"
    class: closed_room
    position: [9.1202, 16.7876]
    door:
      jamb_a: [9.1202, 16.2838]
      jamb_b: [9.1202, 17.2914]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d022"
    class: closed_room
    position: [-0.6421, 18.2164]
    door:
      jamb_a: [-0.1959, 18.2164]
      jamb_b: [-1.0882, 18.2164]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d023"
    class: open_room
    position: [-4.2513, 18.2164]
    door:
      jamb_a: [-3.7919, 18.2164]
      jamb_b: [-4.7106, 18.2164]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 111.4
  - id: "d024"
    class: closed_room
    position: [4.2146, 20.3585]
    door:
      jamb_a: [4.7445, 20.3585]
      jamb_b: [3.6846, 20.3585]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d025"
    class: closed_room
    position: [-4.9743, 20.3585]
    door:
      jamb_a: [-4.5404, 20.3585]
      jamb_b: [-5.4083, 20.3585]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d026"
    class: open_room
    position: [-7.0887, 20.3585]
    door:
      jamb_a: [-6.6583, 20.3585]
      jamb_b: [-7.5191, 20.3585]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 98.4
  - id: "d027"
    class: open_room
    position: [-21.2569, -5.963]
    door:
      jamb_a: [-21.2569, -5.4901]
      jamb_b: [-21.2569, -6.4358]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 131.5
  - id: "d028"
    class: closed_room
    position: [-21.2569, -9.1345]
    door:
      jamb_a: [-21.2569, -8.7107]
      jamb_b: [-21.2569, -9.5583]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d029"
    class: closed_room
    position: [-23.2035, 1.1295]
    door:
      jamb_a: [-23.2035, 1.5833]
      jamb_b: [-23.2035, 0.6757]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d030"
    class: closed_room
    position: [-23.2035, -3.0182]
    door:
      jamb_a: [-23.2035, -2.5833]
      jamb_b: [-23.2035, -3.453]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d031"
    class: closed_room
    position: [-23.2035, -6.8477]
    door:
      jamb_a: [-23.2035, -6.3808]
      jamb_b: [-23.2035, -7.3145]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d032"
    class: closed_room
    position: [-23.2035, -9.6549]
    door:
      jamb_a: [-23.2035, -9.2148]
      jamb_b: [-23.2035, -10.0949]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d033"
    class: open_room
    position: [-23.2035, 7.6448]
    door:
      jamb_a: [-23.2035, 7.1793]
      jamb_b: [-23.2035, 8.1103]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d034"
    class: closed_room
    position: [0.2192, -12.5169]
    door:
      jamb_a: [0.7568, -12.5169]
      jamb_b: [-0.3185, -12.5169]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d035"
    class: closed_room
    position: [7.852, -12.5169]
    door:
      jamb_a: [7.3989, -12.5169]
      jamb_b: [8.3051, -12.5169]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d036"
    class: open_room
    position: [-23.2035, 12.6611]
    door:
      jamb_a: [-23.2035, 12.1079]
      jamb_b: [-23.2035, 13.2144]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 118.7
  - id: "d037"
    class: closed_room
    position: [-21.2569, 14.6323]
    door:
      jamb_a: [-21.2569, 14.1829]
      jamb_b: [-21.2569, 15.0816]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d038"
    class: closed_room
    position: [-13.7678, 10.9742]
    door:
      jamb_a: [-14.2196, 10.9742]
      jamb_b: [-13.3159, 10.9742]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d039"
    class: closed_room
    position: [22.9943, -0.4007]
    door:
      jamb_a: [22.9943, 0.0734]
      jamb_b: [22.9943, -0.8747]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d040"
    class: closed_room
    position: [22.9943, 6.986]
    door:
      jamb_a: [22.9943, 6.5773]
      jamb_b: [22.9943, 7.3946]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d041"
    class: open_room
    position: [20.4218, -11.0399]
    door:
      jamb_a: [20.7278, -10.7778]
      jamb_b: [20.1157, -11.3021]
      hinge: b
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 82.7
  - id: "d042"
    class: open_room
    position: [18.2247, -12.9219]
    door:
      jamb_a: [18.5677, -12.6281]
      jamb_b: [17.8817, -13.2157]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 128.1
  - id: "d043"
    class: closed_room
    position: [18.6218, -7.9857]
    door:
      jamb_a: [18.9912, -7.6692]
      jamb_b: [18.2523, -8.3022]
      hinge: b
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d044"
    class: closed_room
    position: [17.0147, -9.3622]
    door:
      jamb_a: [17.4583, -8.9822]
      jamb_b: [16.5711, -9.7422]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d045"
    class: closed_room
    position: [-14.0133, -6.6277]
    door:
      jamb_a: [-13.5391, -6.6277]
      jamb_b: [-14.4875, -6.6277]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d046"
    class: closed_room
    position: [-17.233, -12.9847]
    door:
      jamb_a: [-17.233, -12.3999]
      jamb_b: [-17.233, -13.5695]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d047"
    class: closed_room
    position: [-15.7548, -15.4115]
    door:
      jamb_a: [-16.202, -15.4115]
      jamb_b: [-15.3075, -15.4115]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d048"
    class: closed_room
    position: [-11.7818, -15.4115]
    door:
      jamb_a: [-12.3694, -15.4115]
      jamb_b: [-11.1942, -15.4115]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d049"
    class: closed_room
    position: [-9.1461, -15.4115]
    door:
      jamb_a: [-9.6426, -15.4115]
      jamb_b: [-8.6496, -15.4115]
      hinge: a
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d050"
    class: closed_room
    position: [-4.9041, -15.4115]
    door:
      jamb_a: [-5.3292, -15.4115]
      jamb_b: [-4.4791, -15.4115]
      hinge: a
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "c001"
    class: corridor
    position: [-21.3819, 4.1208]
    intersection: j001
  - id: "c002"
    class: corridor
    position: [-22.2302, 3.2259]
    intersection: j001
  - id: "c003"
    class: corridor
    position: [-22.2302, 5.0158]
    intersection: j001
  - id: "c004"
    class: corridor
    position: [21.1339, 3.1353]
    intersection: j002
  - id: "c005"
    class: corridor
    position: [22.0016, 1.2901]
    intersection: j002
  - id: "c006"
    class: corridor
    position: [22.0016, 4.9805]
    intersection: j002
  - id: "c007"
    class: corridor
    position: [3.8722, -9.6473]
    intersection: j003
  - id: "c008"
    class: corridor
    position: [1.8941, -11.0196]
    intersection: j003
  - id: "c009"
    class: corridor
    position: [5.8504, -11.0196]
    intersection: j003
  - id: "c010"
    class: corridor
    position: [7.5794, 18.3414]
    intersection: j004
  - id: "c011"
    class: corridor
    position: [6.1636, 19.2875]
    intersection: j004
  - id: "c012"
    class: corridor
    position: [-22.2302, 9.1891]
    intersection: j005
  - id: "c013"
    class: corridor
    position: [-22.2302, 10.8492]
    intersection: j005
  - id: "c014"
    class: corridor
    position: [-21.3819, 10.0192]
    intersection: j005
  - id: "c015"
    class: corridor
    position: [22.0016, -6.5332]
    intersection: j006
  - id: "c016"
    class: corridor
    position: [22.0016, -7.3887]
    intersection: j006
