# navfeat labels (format: docs/labels.md). Positions in metres, map frame.
version: 1
map: ../maps/gen_campus_b.yaml
features:
  - id: "d001"
    class: closed_room
    position: [-1.975, -6.3596]
    door:
      jamb_a: [-2.3217, -6.6196]
      jamb_b: [-1.6282, -6.0995]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d002"
    class: open_room
    position: [-3.6325, -7.6024]
    door:
      jamb_a: [-3.992, -7.872]
      jamb_b: [-3.2729, -7.3328]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 32.1
  - id: "d003"
    class: closed_room
    position: [2.2393, -3.1994]
    door:
      jamb_a: [1.842, -3.4973]
      jamb_b: [2.6366, -2.9014]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d004"
    class: closed_room
    position: [4.6065, -1.4242]
    door:
      jamb_a: [4.2267, -1.709]
      jamb_b: [4.9863, -1.1394]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d005"
    class: closed_room
    position: [7.5325, 0.7699]
    door:
      jamb_a: [7.1822, 0.5073]
      jamb_b: [7.8827, 1.0325]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d006"
    class: closed_room
    position: [5.5625, 1.6256]
    door:
      jamb_a: [5.8216, 1.28]
      jamb_b: [5.3033, 1.9711]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d007"
    class: closed_room
    position: [-1.3925, -8.7592]
    door:
      jamb_a: [-1.745, -9.0235]
      jamb_b: [-1.04, -8.4948]
      hinge: b
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d008"
    class: open_room
    position: [0.6377, -7.2368]
    door:
      jamb_a: [0.2009, -7.5643]
      jamb_b: [1.0745, -6.9092]
      hinge: b
      swing: left
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d009"
    class: closed_room
    position: [3.2587, -5.2714]
    door:
      jamb_a: [2.9176, -5.5271]
      jamb_b: [3.5997, -5.0156]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d010"
    class: closed_room
    position: [2.7283, -8.0729]
    door:
      jamb_a: [2.4608, -7.7162]
      jamb_b: [2.9958, -8.4296]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d011"
    class: closed_room
    position: [6.0045, -3.2123]
    door:
      jamb_a: [5.5624, -3.5438]
      jamb_b: [6.4466, -2.8808]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d012"
    class: open_room
    position: [7.9285, -1.7696]
    door:
      jamb_a: [7.5662, -2.0412]
      jamb_b: [8.2908, -1.4979]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 92.8
  - id: "d013"
    class: closed_room
    position: [10.5758, 0.2156]
    door:
      jamb_a: [10.1064, -0.1364]
      jamb_b: [11.0451, 0.5675]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d014"
    class: closed_room
    position: [-8.2418, -9.2709]
    door:
      jamb_a: [-7.9806, -9.6193]
      jamb_b: [-8.503, -8.9226]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d015"
    class: open_room
    position: [-11.8888, 3.5661]
    door:
      jamb_a: [-12.2502, 3.2951]
      jamb_b: [-11.5274, 3.8371]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 161.3
  - id: "d016"
    class: closed_room
    position: [-9.58, 2.9124]
    door:
      jamb_a: [-9.9277, 2.6516]
      jamb_b: [-9.2322, 3.1731]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d017"
    class: closed_room
    position: [-3.532, 11.7628]
    door:
      jamb_a: [-3.2052, 11.3271]
      jamb_b: [-3.8587, 12.1985]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d018"
    class: open_room
    position: [-1.0463, 14.2002]
    door:
      jamb_a: [-0.7656, 13.8258]
      jamb_b: [-1.3271, 14.5745]
      hinge: b
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 95.5
  - id: "d019"
    class: closed_room
    position: [11.0945, 5.584]
    door:
      jamb_a: [11.3856, 5.1957]
      jamb_b: [10.8033, 5.9722]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d020"
    class: closed_room
    position: [14.5768, 0.9401]
    door:
      jamb_a: [14.2933, 1.3181]
      jamb_b: [14.8602, 0.5621]
      hinge: a
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d021"
    class: closed_room
    position: [-12.0408, -4.2048]
    door:
      jamb_a: [-11.7853, -4.5455]
      jamb_b: [-12.2964, -3.864]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d022"
    class: closed_room
    position: [-4.1494, 6.9846]
    door:
      jamb_a: [-4.4784, 6.7379]
      jamb_b: [-3.8203, 7.2313]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d023"
    class: open_room
    position: [-3.9275, -0.2228]
    door:
      jamb_a: [-4.21, 0.154]
      jamb_b: [-3.6449, -0.5996]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 87.5
  - id: "d024"
    class: closed_room
    position: [-9.2981, -14.6456]
    door:
      jamb_a: [-9.6567, -14.1672]
      jamb_b: [-8.9394, -15.1239]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d025"
    class: closed_room
    position: [-7.8608, -16.5622]
    door:
      jamb_a: [-8.1182, -16.2189]
      jamb_b: [-7.6034, -16.9055]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d026"
    class: open_room
    position: [-12.2604, -14.0178]
    door:
      jamb_a: [-12.5424, -13.6416]
      jamb_b: [-11.9783, -14.3939]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 79.9
  - id: "d027"
    class: closed_room
    position: [-9.5959, -17.571]
    door:
      jamb_a: [-9.9219, -17.1362]
      jamb_b: [-9.2699, -18.0057]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d028"
    class: closed_room
    position: [12.7527, -7.4377]
    door:
      jamb_a: [13.1114, -7.1687]
      jamb_b: [12.3941, -7.7066]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d029"
    class: closed_room
    position: [11.5536, 13.2543]
    door:
      jamb_a: [11.148, 12.9502]
      jamb_b: [11.9591, 13.5584]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d030"
    class: closed_room
    position: [14.7265, 15.6336]
    door:
      jamb_a: [14.3201, 15.3289]
      jamb_b: [15.1328, 15.9383]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d031"
    class: open_room
    position: [14.947, 13.5858]
    door:
      jamb_a: [14.5721, 13.3046]
      jamb_b: [15.3219, 13.8669]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 129.2
  - id: "d032"
    class: closed_room
    position: [1.9571, 6.0581]
    door:
      jamb_a: [2.4181, 6.4038]
      jamb_b: [1.496, 5.7124]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d033"
    class: open_room
    position: [4.4662, 7.9396]
    door:
      jamb_a: [4.8854, 8.254]
      jamb_b: [4.0469, 7.6252]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d034"
    class: closed_room
    position: [-14.1136, 12.2827]
    door:
      jamb_a: [-13.6447, 12.2141]
      jamb_b: [-14.5824, 12.3512]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d035"
    class: open_room
    position: [6.9808, -11.766]
    door:
      jamb_a: [7.3421, -11.495]
      jamb_b: [6.6194, -12.0369]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 89.7
  - id: "d036"
    class: open_room
    position: [4.2898, -13.7839]
    door:
      jamb_a: [4.72, -13.4612]
      jamb_b: [3.8595, -14.1065]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 84.7
  - id: "d037"
    class: closed_room
    position: [6.324, -14.5584]
    door:
      jamb_a: [6.0672, -14.216]
      jamb_b: [6.5807, -14.9008]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "c001"
    class: corridor
    position: [-4.45, -9.6337]
    intersection: j001
  - id: "c002"
    class: corridor
    position: [-6.1322, -9.6332]
    intersection: j001
  - id: "c003"
    class: corridor
    position: [11.2044, 2.1052]
    intersection: j002
  - id: "c004"
    class: corridor
    position: [11.3484, 3.4751]
    intersection: j002
  - id: "c005"
    class: corridor
    position: [12.5598, 1.8596]
    intersection: j002
  - id: "c006"
    class: corridor
    position: [-12.8906, 1.6223]
    intersection: j003
  - id: "c007"
    class: corridor
    position: [-13.4697, 0.1518]
    intersection: j003
  - id: "c008"
    class: corridor
    position: [-1.1501, 11.4626]
    intersection: j004
  - id: "c009"
    class: corridor
    position: [-1.9332, 9.8391]
    intersection: j004
  - id: "c010"
    class: corridor
    position: [-3.3782, 14.4337]
    intersection: j005
  - id: "c011"
    class: corridor
    position: [-5.3682, 14.4199]
    intersection: j005
  - id: "c012"
    class: corridor
    position: [-2.8074, 16.3402]
    intersection: j005
  - id: "c013"
    class: corridor
    position: [7.7157, 8.3194]
    intersection: j006
  - id: "c014"
    class: corridor
    position: [8.0092, 9.4899]
    intersection: j006
  - id: "c015"
    class: corridor
    position: [6.5099, 8.3656]
    intersection: j006
  - id: "c016"
    class: corridor
    position: [15.9958, -2.7225]
    intersection: j007
  - id: "c017"
    class: corridor
    position: [15.7566, -3.9654]
    intersection: j007
  - id: "c018"
    class: corridor
    position: [-8.3592, -6.6633]
    intersection: j008
  - id: "c019"
    class: corridor
    position: [-9.4807, -5.1677]
    intersection: j008
  - id: "c020"
    class: corridor
    position: [-9.9964, -6.7227]
    intersection: j008
  - id: "c021"
    class: corridor
    position: [-13.4522, -9.3142]
    intersection: j009
  - id: "c022"
    class: corridor
    position: [-13.5888, -10.5849]
    intersection: j009
  - id: "c023"
    class: corridor
    position: [-7.9392, 5.3353]
    intersection: j010
  - id: "c024"
    class: corridor
    position: [-6.6741, 6.2839]
    intersection: j010
  - id: "c025"
    class: corridor
    position: [-6.8092, 5.1463]
    intersection: j010
  - id: "c026"
    class: corridor
    position: [-8.193, 12.3016]
    intersection: j011
  - id: "c027"
    class: corridor
    position: [-8.8021, 12.3907]
    intersection: j011
  - id: "c028"
    class: corridor
    position: [9.8067, -8.4271]
    intersection: j012
  - id: "c029"
    class: corridor
    position: [8.5147, -9.3959]
    intersection: j012
  - id: "c030"
    class: corridor
    position: [9.6712, -9.5922]
    intersection: j012
regions:
  - split: train
    polygon: [[-24.25, -22.25], [1.297, -22.25], [1.297, 21.55], [-24.25, 21.55]]
  - split: test
    polygon: [[1.297, -22.25], [21.5, -22.25], [21.5, 21.55], [1.297, 21.55]]
