# navfeat labels (format: docs/labels.md). Positions in metres, map frame.
version: 1
map: ../maps/gen_campus_a.yaml
split: train
features:
  - id: "d001"
    class: closed_room
    position: [-21.12775, 0.6317999999999999]
    door:
      jamb_a: [-21.5816, 0.5192]
      jamb_b: [-20.6739, 0.7444]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d002"
    class: closed_room
    position: [-17.02055, 1.65075]
    door:
      jamb_a: [-17.5063, 1.5302]
      jamb_b: [-16.5348, 1.7713]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d003"
    class: open_room
    position: [-13.9634, 2.4092000000000002]
    door:
      jamb_a: [-14.5107, 2.2734]
      jamb_b: [-13.4161, 2.545]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 85.8
  - id: "d004"
    class: closed_room
    position: [-21.3917, -1.4559000000000002]
    door:
      jamb_a: [-21.8191, -1.5619]
      jamb_b: [-20.9643, -1.3499]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d005"
    class: closed_room
    position: [-17.35765, -0.45505]
    door:
      jamb_a: [-17.8543, -0.5783]
      jamb_b: [-16.861, -0.3318]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d006"
    class: closed_room
    position: [-14.3408, -1.30495]
    door:
      jamb_a: [-14.4515, -0.8588]
      jamb_b: [-14.2301, -1.7511]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d007"
    class: closed_room
    position: [-8.04755, 3.87695]
    door:
      jamb_a: [-8.4775, 3.7703]
      jamb_b: [-7.6176, 3.9836]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d008"
    class: closed_room
    position: [-7.98015, 1.8715000000000002]
    door:
      jamb_a: [-8.4331, 1.7591]
      jamb_b: [-7.5272, 1.9839]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d009"
    class: open_room
    position: [17.0621, 11.980450000000001]
    door:
      jamb_a: [17.1732, 11.5327]
      jamb_b: [16.951, 12.4282]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 48.2
  - id: "d010"
    class: closed_room
    position: [15.60515, 17.853]
    door:
      jamb_a: [15.7034, 17.457]
      jamb_b: [15.5069, 18.249]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d011"
    class: closed_room
    position: [16.37125, 14.76495]
    door:
      jamb_a: [16.4811, 14.3221]
      jamb_b: [16.2614, 15.2078]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d012"
    class: closed_room
    position: [13.8978, 13.016649999999998]
    door:
      jamb_a: [14.3177, 13.1208]
      jamb_b: [13.4779, 12.9125]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d013"
    class: closed_room
    position: [18.620449999999998, 13.4933]
    door:
      jamb_a: [18.7311, 13.0473]
      jamb_b: [18.5098, 13.9393]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d014"
    class: closed_room
    position: [17.63075, 17.482550000000003]
    door:
      jamb_a: [17.7416, 17.0359]
      jamb_b: [17.5199, 17.9292]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d015"
    class: open_room
    position: [-7.3391, -9.876149999999999]
    door:
      jamb_a: [-7.4467, -9.4426]
      jamb_b: [-7.2315, -10.3097]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 81.3
  - id: "d016"
    class: closed_room
    position: [-8.7661, -11.96505]
    door:
      jamb_a: [-8.878, -11.5141]
      jamb_b: [-8.6542, -12.416]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d017"
    class: closed_room
    position: [-3.11225, -5.28355]
    door:
      jamb_a: [-3.5663, -5.3962]
      jamb_b: [-2.6582, -5.1709]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d018"
    class: closed_room
    position: [-16.25725, -10.4265]
    door:
      jamb_a: [-15.7397, -10.2981]
      jamb_b: [-16.7748, -10.5549]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d019"
    class: open_room
    position: [-21.97875, -11.846]
    door:
      jamb_a: [-21.5603, -11.7422]
      jamb_b: [-22.3972, -11.9498]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d020"
    class: closed_room
    position: [-19.2347, -9.2835]
    door:
      jamb_a: [-18.7671, -9.1675]
      jamb_b: [-19.7023, -9.3995]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d021"
    class: open_room
    position: [-21.45365, -9.834]
    door:
      jamb_a: [-20.9554, -9.7104]
      jamb_b: [-21.9519, -9.9576]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 100.9
  - id: "d022"
    class: open_room
    position: [-5.1107, -18.857999999999997]
    door:
      jamb_a: [-5.2141, -18.4412]
      jamb_b: [-5.0073, -19.2748]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 58.2
  - id: "d023"
    class: closed_room
    position: [-7.3595, -17.634700000000002]
    door:
      jamb_a: [-7.4681, -17.1969]
      jamb_b: [-7.2509, -18.0725]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d024"
    class: closed_room
    position: [1.51045, 6.24825]
    door:
      jamb_a: [1.0866, 6.1431]
      jamb_b: [1.9343, 6.3534]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d025"
    class: closed_room
    position: [4.2672, 6.9322]
    door:
      jamb_a: [3.8488, 6.8284]
      jamb_b: [4.6856, 7.036]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d026"
    class: open_room
    position: [6.418699999999999, 7.465999999999999]
    door:
      jamb_a: [5.9376, 7.3466]
      jamb_b: [6.8998, 7.5854]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 64.5
  - id: "d027"
    class: closed_room
    position: [-1.34545, 3.51755]
    door:
      jamb_a: [-1.843, 3.3941]
      jamb_b: [-0.8479, 3.641]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d028"
    class: closed_room
    position: [3.21955, 4.65015]
    door:
      jamb_a: [2.7671, 4.5379]
      jamb_b: [3.672, 4.7624]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d029"
    class: open_room
    position: [5.5268999999999995, 5.2226]
    door:
      jamb_a: [4.9485, 5.0791]
      jamb_b: [6.1053, 5.3661]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 119.4
  - id: "d030"
    class: closed_room
    position: [8.2941, 5.9091000000000005]
    door:
      jamb_a: [7.8406, 5.7966]
      jamb_b: [8.7476, 6.0216]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d031"
    class: open_room
    position: [12.18085, 6.8734]
    door:
      jamb_a: [11.7899, 6.7764]
      jamb_b: [12.5718, 6.9704]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 144.7
  - id: "d032"
    class: closed_room
    position: [15.342400000000001, 7.6578]
    door:
      jamb_a: [14.8511, 7.5359]
      jamb_b: [15.8337, 7.7797]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d033"
    class: closed_room
    position: [-7.46565, 13.1507]
    door:
      jamb_a: [-7.3586, 12.7194]
      jamb_b: [-7.5727, 13.582]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d034"
    class: open_room
    position: [-4.01205, 7.043799999999999]
    door:
      jamb_a: [-3.9024, 6.6019]
      jamb_b: [-4.1217, 7.4857]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 81.6
  - id: "d035"
    class: closed_room
    position: [-5.30835, 12.26885]
    door:
      jamb_a: [-5.201, 11.836]
      jamb_b: [-5.4157, 12.7017]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d036"
    class: open_room
    position: [-2.6932, 9.0649]
    door:
      jamb_a: [-3.1192, 8.9592]
      jamb_b: [-2.2672, 9.1706]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 119
  - id: "d037"
    class: closed_room
    position: [-3.67745, 17.998350000000002]
    door:
      jamb_a: [-4.1235, 17.8877]
      jamb_b: [-3.2314, 18.109]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d038"
    class: closed_room
    position: [4.92035, -3.2907]
    door:
      jamb_a: [4.4603, -3.4048]
      jamb_b: [5.3804, -3.1766]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d039"
    class: closed_room
    position: [2.9368, -3.7828]
    door:
      jamb_a: [2.5167, -3.887]
      jamb_b: [3.3569, -3.6786]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d040"
    class: closed_room
    position: [2.57925, -5.7532]
    door:
      jamb_a: [2.1592, -5.8574]
      jamb_b: [2.9993, -5.649]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d041"
    class: closed_room
    position: [5.1059, -7.8319]
    door:
      jamb_a: [4.9948, -7.3841]
      jamb_b: [5.217, -8.2797]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d042"
    class: closed_room
    position: [-22.83695, 15.0675]
    door:
      jamb_a: [-22.7333, 14.6498]
      jamb_b: [-22.9406, 15.4852]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d043"
    class: closed_room
    position: [-23.9511, 19.5582]
    door:
      jamb_a: [-23.8424, 19.1202]
      jamb_b: [-24.0598, 19.9962]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d044"
    class: closed_room
    position: [-21.82915, 18.51625]
    door:
      jamb_a: [-21.7191, 18.0726]
      jamb_b: [-21.9392, 18.9599]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d045"
    class: closed_room
    position: [-21.1433, 8.24115]
    door:
      jamb_a: [-21.2634, 8.7252]
      jamb_b: [-21.0232, 7.7571]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d046"
    class: closed_room
    position: [11.0205, -11.037749999999999]
    door:
      jamb_a: [10.907, -10.5804]
      jamb_b: [11.134, -11.4951]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d047"
    class: closed_room
    position: [8.8935, -12.0788]
    door:
      jamb_a: [8.7825, -11.6314]
      jamb_b: [9.0045, -12.5262]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d048"
    class: closed_room
    position: [1.9322, 19.390099999999997]
    door:
      jamb_a: [1.4254, 19.2644]
      jamb_b: [2.439, 19.5158]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d049"
    class: open_room
    position: [5.4895499999999995, 20.27265]
    door:
      jamb_a: [5.0432, 20.1619]
      jamb_b: [5.9359, 20.3834]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d050"
    class: closed_room
    position: [3.34185, 17.87585]
    door:
      jamb_a: [2.9096, 17.7686]
      jamb_b: [3.7741, 17.9831]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d051"
    class: open_room
    position: [21.7324, 0.9502]
    door:
      jamb_a: [21.6222, 1.3943]
      jamb_b: [21.8426, 0.5061]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 84.4
  - id: "d052"
    class: open_room
    position: [20.1009, -0.26785000000000003]
    door:
      jamb_a: [19.9991, 0.1426]
      jamb_b: [20.2027, -0.6783]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 83.6
  - id: "d053"
    class: closed_room
    position: [10.5587, 1.14105]
    door:
      jamb_a: [10.9769, 1.2448]
      jamb_b: [10.1405, 1.0373]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d054"
    class: closed_room
    position: [-13.7746, 18.121250000000003]
    door:
      jamb_a: [-13.9124, 17.6868]
      jamb_b: [-13.6368, 18.5557]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d055"
    class: closed_room
    position: [12.44415, -16.77615]
    door:
      jamb_a: [12.3385, -16.3503]
      jamb_b: [12.5498, -17.202]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d056"
    class: open_room
    position: [10.355699999999999, -17.97235]
    door:
      jamb_a: [10.2412, -17.5108]
      jamb_b: [10.4702, -18.4339]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 103.8
  - id: "d057"
    class: closed_room
    position: [18.6389, -11.357500000000002]
    door:
      jamb_a: [18.2259, -11.46]
      jamb_b: [19.0519, -11.255]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d058"
    class: closed_room
    position: [21.262500000000003, -10.7066]
    door:
      jamb_a: [20.8456, -10.81]
      jamb_b: [21.6794, -10.6032]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d059"
    class: closed_room
    position: [19.933100000000003, -13.14075]
    door:
      jamb_a: [19.3636, -13.282]
      jamb_b: [20.5026, -12.9995]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d060"
    class: open_room
    position: [22.665999999999997, -12.4627]
    door:
      jamb_a: [22.1529, -12.59]
      jamb_b: [23.1791, -12.3354]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d061"
    class: closed_room
    position: [21.9906, -16.3185]
    door:
      jamb_a: [21.884, -15.8888]
      jamb_b: [22.0972, -16.7482]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "c001"
    class: corridor
    position: [18.8485, 8.6771]
    intersection: j001
  - id: "c002"
    class: corridor
    position: [18.4458, 10.3005]
    intersection: j001
  - id: "c003"
    class: corridor
    position: [17.8771, 9.2977]
    intersection: j001
  - id: "c004"
    class: corridor
    position: [-12.0499, 1.8729]
    intersection: j002
  - id: "c005"
    class: corridor
    position: [-10.4989, 2.2577]
    intersection: j002
  - id: "c006"
    class: corridor
    position: [-11.073, 1.2536]
    intersection: j002
  - id: "c007"
    class: corridor
    position: [-9.0487, -6.9058]
    intersection: j003
  - id: "c008"
    class: corridor
    position: [-8.6787, -8.3969]
    intersection: j003
  - id: "c009"
    class: corridor
    position: [-8.0882, -7.4589]
    intersection: j003
  - id: "c010"
    class: corridor
    position: [-9.6392, -7.8437]
    intersection: j003
  - id: "c011"
    class: corridor
    position: [6.9699, -3.7231]
    intersection: j004
  - id: "c012"
    class: corridor
    position: [8.1376, -4.2248]
    intersection: j004
  - id: "c013"
    class: corridor
    position: [-7.3084, -13.9203]
    intersection: j005
  - id: "c014"
    class: corridor
    position: [-6.927, -15.4577]
    intersection: j005
  - id: "c015"
    class: corridor
    position: [-7.8932, -14.8814]
    intersection: j005
  - id: "c016"
    class: corridor
    position: [-4.9549, 3.6331]
    intersection: j006
  - id: "c017"
    class: corridor
    position: [-3.4103, 4.0164]
    intersection: j006
  - id: "c018"
    class: corridor
    position: [-4.384, 4.6365]
    intersection: j006
  - id: "c019"
    class: corridor
    position: [-7.0652, 15.4433]
    intersection: j007
  - id: "c020"
    class: corridor
    position: [-6.4758, 16.3721]
    intersection: j007
  - id: "c021"
    class: corridor
    position: [-8.0204, 15.9889]
    intersection: j007
  - id: "c022"
    class: corridor
    position: [-21.4984, 13.4276]
    intersection: j008
  - id: "c023"
    class: corridor
    position: [-21.1326, 11.9532]
    intersection: j008
  - id: "c024"
    class: corridor
    position: [-20.5785, 12.8732]
    intersection: j008
  - id: "c025"
    class: corridor
    position: [-1.2023, -5.7506]
    intersection: j009
  - id: "c026"
    class: corridor
    position: [0.2842, -5.3818]
    intersection: j009
  - id: "c027"
    class: corridor
    position: [-0.2741, -6.3117]
    intersection: j009
  - id: "c028"
    class: corridor
    position: [-0.644, -4.8206]
    intersection: j009
  - id: "c029"
    class: corridor
    position: [-0.9224, 17.7499]
    intersection: j010
  - id: "c030"
    class: corridor
    position: [0.538, 18.1122]
    intersection: j010
  - id: "c031"
    class: corridor
    position: [-0.0093, 17.1938]
    intersection: j010
  - id: "c032"
    class: corridor
    position: [19.7253, 5.143]
    intersection: j011
  - id: "c033"
    class: corridor
    position: [20.0942, 3.6562]
    intersection: j011
  - id: "c034"
    class: corridor
    position: [19.1397, 4.2085]
    intersection: j011
  - id: "c035"
    class: corridor
    position: [-14.7129, 14.3285]
    intersection: j012
  - id: "c036"
    class: corridor
    position: [-16.4243, 13.9039]
    intersection: j012
  - id: "c037"
    class: corridor
    position: [-15.6121, 15.2929]
    intersection: j012
  - id: "c038"
    class: corridor
    position: [10.4484, -13.539]
    intersection: j013
  - id: "c039"
    class: corridor
    position: [10.8704, -15.2398]
    intersection: j013
  - id: "c040"
    class: corridor
    position: [11.6421, -14.1456]
    intersection: j013
