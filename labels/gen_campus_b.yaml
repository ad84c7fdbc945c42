# navfeat labels (format: docs/labels.md). Positions in metres, map frame.
version: 1
map: ../maps/gen_campus_b.yaml
features:
  - id: "d001"
    class: closed_room
    position: [-5.09385, -8.69835]
    door:
      jamb_a: [-5.4406, -8.9584]
      jamb_b: [-4.7471, -8.4383]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d002"
    class: open_room
    position: [-5.20645, -11.61915]
    door:
      jamb_a: [-5.5705, -11.8921]
      jamb_b: [-4.8424, -11.3462]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 77.9
  - id: "d003"
    class: open_room
    position: [-2.24615, -9.39925]
    door:
      jamb_a: [-2.6972, -9.7375]
      jamb_b: [-1.7951, -9.061]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 85.1
  - id: "d004"
    class: closed_room
    position: [-11.52375, -10.788250000000001]
    door:
      jamb_a: [-11.2577, -11.143]
      jamb_b: [-11.7898, -10.4335]
      hinge: a
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d005"
    class: closed_room
    position: [-12.485299999999999, 3.1188000000000002]
    door:
      jamb_a: [-12.9132, 2.7979]
      jamb_b: [-12.0574, 3.4397]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d006"
    class: closed_room
    position: [-14.17315, 1.85315]
    door:
      jamb_a: [-14.5251, 1.5892]
      jamb_b: [-13.8212, 2.1171]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d007"
    class: closed_room
    position: [-13.62855, -0.12359999999999999]
    door:
      jamb_a: [-14.0709, -0.4553]
      jamb_b: [-13.1862, 0.2081]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d008"
    class: closed_room
    position: [-6.2927, 9.5505]
    door:
      jamb_a: [-6.0315, 9.2022]
      jamb_b: [-6.5539, 9.8988]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d009"
    class: closed_room
    position: [-3.74365, 11.90325]
    door:
      jamb_a: [-3.4645, 11.531]
      jamb_b: [-4.0228, 12.2755]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d010"
    class: closed_room
    position: [-12.52805, 14.11195]
    door:
      jamb_a: [-12.0877, 14.4422]
      jamb_b: [-12.9684, 13.7817]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d011"
    class: open_room
    position: [-15.237549999999999, 12.080100000000002]
    door:
      jamb_a: [-14.8631, 12.3609]
      jamb_b: [-15.612, 11.7993]
      hinge: a
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 115.8
  - id: "d012"
    class: closed_room
    position: [11.973749999999999, 6.6677]
    door:
      jamb_a: [12.3978, 6.5992]
      jamb_b: [11.5497, 6.7362]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d013"
    class: closed_room
    position: [-15.874, -8.1887]
    door:
      jamb_a: [-15.5289, -7.9299]
      jamb_b: [-16.2191, -8.4475]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d014"
    class: open_room
    position: [-6.885, 4.933199999999999]
    door:
      jamb_a: [-7.3593, 4.5775]
      jamb_b: [-6.4107, 5.2889]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d015"
    class: closed_room
    position: [1.8447500000000001, -3.4951999999999996]
    door:
      jamb_a: [1.3765, -3.8463]
      jamb_b: [2.313, -3.1441]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d016"
    class: closed_room
    position: [4.6607, -1.38355]
    door:
      jamb_a: [4.3216, -1.6378]
      jamb_b: [4.9998, -1.1293]
      hinge: b
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d017"
    class: open_room
    position: [3.4450000000000003, -5.1316500000000005]
    door:
      jamb_a: [3.077, -5.4076]
      jamb_b: [3.813, -4.8557]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 59
  - id: "d018"
    class: closed_room
    position: [6.64835, -2.7295499999999997]
    door:
      jamb_a: [6.3054, -2.9867]
      jamb_b: [6.9913, -2.4724]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d019"
    class: open_room
    position: [12.1523, 1.3977499999999998]
    door:
      jamb_a: [11.8275, 1.1542]
      jamb_b: [12.4771, 1.6413]
      hinge: a
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 77.6
  - id: "d020"
    class: open_room
    position: [8.366900000000001, -1.4407999999999999]
    door:
      jamb_a: [8.0184, -1.7021]
      jamb_b: [8.7154, -1.1795]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d021"
    class: closed_room
    position: [8.69215, -3.6422999999999996]
    door:
      jamb_a: [8.3941, -3.2448]
      jamb_b: [8.9902, -4.0398]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d022"
    class: open_room
    position: [-20.80465, 10.176649999999999]
    door:
      jamb_a: [-20.4912, 9.7586]
      jamb_b: [-21.1181, 10.5947]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d023"
    class: closed_room
    position: [-0.048250000000000015, 3.3801]
    door:
      jamb_a: [-0.4091, 3.1095]
      jamb_b: [0.3126, 3.6507]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d024"
    class: open_room
    position: [9.088750000000001, -12.8651]
    door:
      jamb_a: [8.7138, -13.1463]
      jamb_b: [9.4637, -12.5839]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 174.6
  - id: "d025"
    class: open_room
    position: [11.0852, -11.36805]
    door:
      jamb_a: [10.7272, -11.6365]
      jamb_b: [11.4432, -11.0996]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "c001"
    class: corridor
    position: [-7.2789, -11.7551]
    intersection: j001
  - id: "c002"
    class: corridor
    position: [-8.9611, -11.7545]
    intersection: j001
  - id: "c003"
    class: corridor
    position: [14.2703, 4.4042]
    intersection: j002
  - id: "c004"
    class: corridor
    position: [11.5536, 2.3671]
    intersection: j002
  - id: "c005"
    class: corridor
    position: [-15.7196, -0.4991]
    intersection: j003
  - id: "c006"
    class: corridor
    position: [-16.2986, -1.9696]
    intersection: j003
  - id: "c007"
    class: corridor
    position: [-3.9791, 9.3412]
    intersection: j004
  - id: "c008"
    class: corridor
    position: [-4.7621, 7.7177]
    intersection: j004
  - id: "c009"
    class: corridor
    position: [-7.5068, 14.0456]
    intersection: j005
  - id: "c010"
    class: corridor
    position: [-9.6693, 14.2617]
    intersection: j005
  - id: "c011"
    class: corridor
    position: [-16.007, 9.5091]
    intersection: j006
  - id: "c012"
    class: corridor
    position: [-18.2143, 9.6917]
    intersection: j006
  - id: "c013"
    class: corridor
    position: [-11.4728, -8.4051]
    intersection: j007
  - id: "c014"
    class: corridor
    position: [-13.0858, -6.2541]
    intersection: j007
  - id: "c015"
    class: corridor
    position: [-13.3557, -8.1368]
    intersection: j007
  - id: "c016"
    class: corridor
    position: [-10.4485, 3.4536]
    intersection: j008
  - id: "c017"
    class: corridor
    position: [-9.1684, 4.4135]
    intersection: j008
  - id: "c018"
    class: corridor
    position: [-9.311, 3.2702]
    intersection: j008
  - id: "c019"
    class: corridor
    position: [-5.9548, -1.2054]
    intersection: j009
  - id: "c020"
    class: corridor
    position: [-4.5367, -1.7631]
    intersection: j009
  - id: "c021"
    class: corridor
    position: [-1.4588, -7.3907]
    intersection: j010
  - id: "c022"
    class: corridor
    position: [-0.0389, -6.3259]
    intersection: j010
  - id: "c023"
    class: corridor
    position: [-0.1431, -7.666]
    intersection: j010
  - id: "c024"
    class: corridor
    position: [4.2297, -13.4973]
    intersection: j011
  - id: "c025"
    class: corridor
    position: [5.6249, -13.8787]
    intersection: j011
regions:
  - split: train
    polygon: [[-26.6, -20.9], [-0.044, -20.9], [-0.044, 21.35], [-26.6, 21.35]]
  - split: test
    polygon: [[-0.044, -20.9], [17.7, -20.9], [17.7, 21.35], [-0.044, 21.35]]
