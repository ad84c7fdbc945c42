# navfeat labels (format: docs/labels.md). Positions in metres, map frame.
version: 1
map: ../maps/gen_office_b.yaml
features:
  - id: "d001"
    class: open_room
    position: [13.302, -14.65]
    door:
      jamb_a: [13.302, -15.216]
      jamb_b: [13.302, -14.0839]
      hinge: b
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 164.3
  - id: "d002"
    class: closed_room
    position: [13.302, -11.7784]
    door:
      jamb_a: [13.302, -12.2462]
      jamb_b: [13.302, -11.3105]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d003"
    class: closed_room
    position: [15.416, -14.7788]
    door:
      jamb_a: [15.416, -15.2309]
      jamb_b: [15.416, -14.3266]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d004"
    class: closed_room
    position: [15.416, -9.6706]
    door:
      jamb_a: [15.416, -10.1489]
      jamb_b: [15.416, -9.1924]
      hinge: a
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d005"
    class: closed_room
    position: [11.7612, 20.9212]
    door:
      jamb_a: [12.3113, 20.9212]
      jamb_b: [11.211, 20.9212]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d006"
    class: open_room
    position: [11.5552, 23.0352]
    door:
      jamb_a: [11.9909, 23.0352]
      jamb_b: [11.1195, 23.0352]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 141.4
  - id: "d007"
    class: closed_room
    position: [-18.0033, 19.2718]
    door:
      jamb_a: [-18.0033, 19.8119]
      jamb_b: [-18.0033, 18.7317]
      hinge: b
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d008"
    class: closed_room
    position: [-18.0033, 13.547]
    door:
      jamb_a: [-18.0033, 14.0879]
      jamb_b: [-18.0033, 13.006]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d009"
    class: open_room
    position: [-18.0033, 6.3945]
    door:
      jamb_a: [-18.0033, 6.8703]
      jamb_b: [-18.0033, 5.9187]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 88.5
  - id: "d010"
    class: closed_room
    position: [-18.0033, 10.5944]
    door:
      jamb_a: [-18.0033, 11.0907]
      jamb_b: [-18.0033, 10.098]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d011"
    class: closed_room
    position: [-16.0827, 11.7157]
    door:
      jamb_a: [-16.5143, 11.7157]
      jamb_b: [-15.6511, 11.7157]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d012"
    class: open_room
    position: [-18.0033, 3.5072]
    door:
      jamb_a: [-18.0033, 3.9213]
      jamb_b: [-18.0033, 3.0931]
      hinge: b
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 84.4
  - id: "d013"
    class: open_room
    position: [-18.0033, -0.3806]
    door:
      jamb_a: [-18.0033, 0.0881]
      jamb_b: [-18.0033, -0.8492]
      hinge: a
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 137.2
  - id: "d014"
    class: closed_room
    position: [-18.0033, -7.0903]
    door:
      jamb_a: [-18.0033, -6.5348]
      jamb_b: [-18.0033, -7.6457]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d015"
    class: open_room
    position: [-18.0033, -2.5602]
    door:
      jamb_a: [-18.0033, -2.0992]
      jamb_b: [-18.0033, -3.0212]
      hinge: b
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 85.1
  - id: "d016"
    class: closed_room
    position: [-18.0033, -13.8232]
    door:
      jamb_a: [-18.0033, -13.3677]
      jamb_b: [-18.0033, -14.2786]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d017"
    class: closed_room
    position: [-18.0033, -9.3333]
    door:
      jamb_a: [-18.0033, -8.8957]
      jamb_b: [-18.0033, -9.7708]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d018"
    class: open_room
    position: [-20.1172, 17.7876]
    door:
      jamb_a: [-20.1172, 18.2235]
      jamb_b: [-20.1172, 17.3516]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 156.3
  - id: "d019"
    class: closed_room
    position: [-20.1172, 13.9402]
    door:
      jamb_a: [-20.1172, 14.4576]
      jamb_b: [-20.1172, 13.4228]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d020"
    class: closed_room
    position: [-20.1172, 11.0449]
    door:
      jamb_a: [-20.1172, 11.4863]
      jamb_b: [-20.1172, 10.6035]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d021"
    class: closed_room
    position: [-20.1172, 7.2795]
    door:
      jamb_a: [-20.1172, 7.7092]
      jamb_b: [-20.1172, 6.8498]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d022"
    class: closed_room
    position: [-20.1172, 3.8109]
    door:
      jamb_a: [-20.1172, 4.2481]
      jamb_b: [-20.1172, 3.3737]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d023"
    class: closed_room
    position: [-20.1172, -1.0638]
    door:
      jamb_a: [-20.1172, -0.5921]
      jamb_b: [-20.1172, -1.5354]
      hinge: a
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d024"
    class: closed_room
    position: [-20.1172, -3.3194]
    door:
      jamb_a: [-20.1172, -2.8836]
      jamb_b: [-20.1172, -3.7552]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d025"
    class: closed_room
    position: [-20.1172, -9.3398]
    door:
      jamb_a: [-20.1172, -8.9249]
      jamb_b: [-20.1172, -9.7548]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d026"
    class: open_room
    position: [-20.1172, -11.6796]
    door:
      jamb_a: [-20.1172, -11.1877]
      jamb_b: [-20.1172, -12.1715]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d027"
    class: closed_room
    position: [-20.1172, -15.3337]
    door:
      jamb_a: [-20.1172, -14.9295]
      jamb_b: [-20.1172, -15.7378]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d028"
    class: open_room
    position: [-10.0121, -17.0986]
    door:
      jamb_a: [-10.5155, -17.0986]
      jamb_b: [-9.5087, -17.0986]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d029"
    class: closed_room
    position: [-13.7328, -19.2125]
    door:
      jamb_a: [-14.171, -19.2125]
      jamb_b: [-13.2945, -19.2125]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d030"
    class: closed_room
    position: [-9.737, -19.2125]
    door:
      jamb_a: [-10.1877, -19.2125]
      jamb_b: [-9.2863, -19.2125]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d031"
    class: closed_room
    position: [5.8264, -17.0986]
    door:
      jamb_a: [5.3644, -17.0986]
      jamb_b: [6.2884, -17.0986]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d032"
    class: closed_room
    position: [6.2817, -19.2125]
    door:
      jamb_a: [5.8539, -19.2125]
      jamb_b: [6.7094, -19.2125]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d033"
    class: closed_room
    position: [0.7517, -22.7526]
    door:
      jamb_a: [0.7517, -22.2802]
      jamb_b: [0.7517, -23.225]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d034"
    class: open_room
    position: [-2.0157, -17.0986]
    door:
      jamb_a: [-2.4545, -17.0986]
      jamb_b: [-1.577, -17.0986]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 83.7
  - id: "d035"
    class: closed_room
    position: [-5.9983, -14.4801]
    door:
      jamb_a: [-5.9983, -14.8991]
      jamb_b: [-5.9983, -14.0611]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d036"
    class: open_room
    position: [-4.1618, -11.2729]
    door:
      jamb_a: [-4.1618, -11.7169]
      jamb_b: [-4.1618, -10.8289]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 95.5
  - id: "d037"
    class: closed_room
    position: [-9.0017, -6.6607]
    door:
      jamb_a: [-8.4049, -6.6607]
      jamb_b: [-9.5984, -6.6607]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d038"
    class: open_room
    position: [13.302, 3.5748]
    door:
      jamb_a: [13.302, 3.1326]
      jamb_b: [13.302, 4.017]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d039"
    class: open_room
    position: [13.302, 8.1099]
    door:
      jamb_a: [13.302, 7.5791]
      jamb_b: [13.302, 8.6407]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 128.3
  - id: "d040"
    class: open_room
    position: [13.302, 10.3161]
    door:
      jamb_a: [13.302, 9.8907]
      jamb_b: [13.302, 10.7414]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d041"
    class: open_room
    position: [13.302, 14.0508]
    door:
      jamb_a: [13.302, 13.5774]
      jamb_b: [13.302, 14.5242]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 160.4
  - id: "d042"
    class: closed_room
    position: [15.416, 5.762]
    door:
      jamb_a: [15.416, 5.3013]
      jamb_b: [15.416, 6.2227]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d043"
    class: closed_room
    position: [15.416, 8.2532]
    door:
      jamb_a: [15.416, 7.8241]
      jamb_b: [15.416, 8.6823]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d044"
    class: closed_room
    position: [15.416, 11.5704]
    door:
      jamb_a: [15.416, 11.1257]
      jamb_b: [15.416, 12.015]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d045"
    class: closed_room
    position: [15.416, 15.5719]
    door:
      jamb_a: [15.416, 15.1323]
      jamb_b: [15.416, 16.0115]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d046"
    class: closed_room
    position: [15.416, 19.4623]
    door:
      jamb_a: [15.416, 19.0145]
      jamb_b: [15.416, 19.91]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d047"
    class: open_room
    position: [17.2734, -8e-04]
    door:
      jamb_a: [16.8278, -8e-04]
      jamb_b: [17.719, -8e-04]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 111.8
  - id: "d048"
    class: closed_room
    position: [9.7534, -8e-04]
    door:
      jamb_a: [10.1658, -8e-04]
      jamb_b: [9.341, -8e-04]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d049"
    class: open_room
    position: [21.4515, -2.6929]
    door:
      jamb_a: [21.4515, -2.223]
      jamb_b: [21.4515, -3.1629]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 98.4
  - id: "d050"
    class: open_room
    position: [21.4515, -8.6376]
    door:
      jamb_a: [21.4515, -8.1719]
      jamb_b: [21.4515, -9.1033]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 74.7
  - id: "d051"
    class: closed_room
    position: [21.4515, -5.0465]
    door:
      jamb_a: [21.4515, -4.5373]
      jamb_b: [21.4515, -5.5556]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d052"
    class: closed_room
    position: [21.4515, -12.0849]
    door:
      jamb_a: [21.4515, -11.5073]
      jamb_b: [21.4515, -12.6625]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d053"
    class: closed_room
    position: [21.4515, 4.1587]
    door:
      jamb_a: [21.4515, 3.7294]
      jamb_b: [21.4515, 4.588]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d054"
    class: closed_room
    position: [21.4515, 10.8669]
    door:
      jamb_a: [21.4515, 10.28]
      jamb_b: [21.4515, 11.4537]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d055"
    class: closed_room
    position: [21.4515, 7.8852]
    door:
      jamb_a: [21.4515, 7.3347]
      jamb_b: [21.4515, 8.4356]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d056"
    class: closed_room
    position: [22.7338, 6.1481]
    door:
      jamb_a: [22.2783, 6.1481]
      jamb_b: [23.1892, 6.1481]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d057"
    class: open_room
    position: [7.9447, -7.7721]
    door:
      jamb_a: [8.383, -7.7721]
      jamb_b: [7.5065, -7.7721]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 89.6
  - id: "d058"
    class: closed_room
    position: [3.9275, -7.7721]
    door:
      jamb_a: [4.42, -7.7721]
      jamb_b: [3.4349, -7.7721]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d059"
    class: closed_room
    position: [4.8995, -5.6638]
    door:
      jamb_a: [5.3633, -5.6638]
      jamb_b: [4.4357, -5.6638]
      hinge: b
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d060"
    class: closed_room
    position: [11.6513, -19.2125]
    door:
      jamb_a: [11.2025, -19.2125]
      jamb_b: [12.1, -19.2125]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d061"
    class: open_room
    position: [-12.5141, 2.9875]
    door:
      jamb_a: [-12.5141, 2.4656]
      jamb_b: [-12.5141, 3.5093]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 125.2
  - id: "d062"
    class: open_room
    position: [-1.8862, -0.115]
    door:
      jamb_a: [-2.3148, -0.115]
      jamb_b: [-1.4575, -0.115]
      hinge: a
      swing: left
      room: left
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d063"
    class: closed_room
    position: [-0.5447, -1.9555]
    door:
      jamb_a: [-1.0147, -1.9555]
      jamb_b: [-0.0747, -1.9555]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d064"
    class: closed_room
    position: [-5.2444, 6.4768]
    door:
      jamb_a: [-5.2444, 6.0156]
      jamb_b: [-5.2444, 6.938]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d065"
    class: closed_room
    position: [-5.2444, 10.5101]
    door:
      jamb_a: [-5.2444, 10.0293]
      jamb_b: [-5.2444, 10.9909]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d066"
    class: open_room
    position: [-5.2444, 14.1679]
    door:
      jamb_a: [-5.2444, 13.7169]
      jamb_b: [-5.2444, 14.6189]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 83.9
  - id: "d067"
    class: closed_room
    position: [-3.5929, 8.3705]
    door:
      jamb_a: [-3.5929, 7.9008]
      jamb_b: [-3.5929, 8.8401]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d068"
    class: closed_room
    position: [-3.5929, 12.9934]
    door:
      jamb_a: [-3.5929, 12.5682]
      jamb_b: [-3.5929, 13.4185]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d069"
    class: closed_room
    position: [1.2511, 20.9212]
    door:
      jamb_a: [1.6962, 20.9212]
      jamb_b: [0.8059, 20.9212]
      hinge: a
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d070"
    class: open_room
    position: [-7.8797, 20.9212]
    door:
      jamb_a: [-7.2982, 20.9212]
      jamb_b: [-8.4612, 20.9212]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 110.9
  - id: "d071"
    class: closed_room
    position: [-11.2568, 20.9212]
    door:
      jamb_a: [-10.7989, 20.9212]
      jamb_b: [-11.7147, 20.9212]
      hinge: b
      swing: right
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d072"
    class: closed_room
    position: [-2.2789, 23.0352]
    door:
      jamb_a: [-1.8274, 23.0352]
      jamb_b: [-2.7303, 23.0352]
      hinge: a
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d073"
    class: open_room
    position: [2.4738, 23.0352]
    door:
      jamb_a: [2.9024, 23.0352]
      jamb_b: [2.0451, 23.0352]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: false
      panel_angle_deg: 0
  - id: "d074"
    class: closed_room
    position: [-12.8104, 23.0352]
    door:
      jamb_a: [-12.2777, 23.0352]
      jamb_b: [-13.3431, 23.0352]
      hinge: b
      swing: left
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d075"
    class: closed_room
    position: [-4.7112, 24.9911]
    door:
      jamb_a: [-4.7112, 24.4256]
      jamb_b: [-4.7112, 25.5567]
      hinge: b
      swing: left
      room: left
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d076"
    class: closed_room
    position: [-15.9318, 23.0352]
    door:
      jamb_a: [-15.4015, 23.0352]
      jamb_b: [-16.4621, 23.0352]
      hinge: b
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d077"
    class: closed_room
    position: [7.3429, 11.1617]
    door:
      jamb_a: [7.3429, 11.5872]
      jamb_b: [7.3429, 10.7361]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "d078"
    class: closed_room
    position: [7.3429, 14.3053]
    door:
      jamb_a: [7.3429, 14.8343]
      jamb_b: [7.3429, 13.7762]
      hinge: a
      swing: right
      room: right
      room_mapped: true
      panel_in_map: true
      panel_angle_deg: 0
  - id: "c001"
    class: corridor
    position: [14.359, -17.2236]
    intersection: j001
  - id: "c002"
    class: corridor
    position: [13.427, -18.1555]
    intersection: j001
  - id: "c003"
    class: corridor
    position: [13.427, 21.9782]
    intersection: j002
  - id: "c004"
    class: corridor
    position: [14.359, 21.0462]
    intersection: j002
  - id: "c005"
    class: corridor
    position: [-19.0602, 21.0462]
    intersection: j003
  - id: "c006"
    class: corridor
    position: [-18.1283, 21.9782]
    intersection: j003
  - id: "c007"
    class: corridor
    position: [-19.0602, -17.2236]
    intersection: j004
  - id: "c008"
    class: corridor
    position: [-18.1283, -18.1555]
    intersection: j004
  - id: "c009"
    class: corridor
    position: [2.588, -18.1555]
    intersection: j005
  - id: "c010"
    class: corridor
    position: [1.7323, -19.0875]
    intersection: j005
  - id: "c011"
    class: corridor
    position: [0.8767, -18.1555]
    intersection: j005
  - id: "c012"
    class: corridor
    position: [-5.8733, -18.1555]
    intersection: j006
  - id: "c013"
    class: corridor
    position: [-4.2868, -18.1555]
    intersection: j006
  - id: "c014"
    class: corridor
    position: [-5.08, -17.2236]
    intersection: j006
  - id: "c015"
    class: corridor
    position: [-5.08, -19.0875]
    intersection: j006
  - id: "c016"
    class: corridor
    position: [-5.08, -9.5119]
    intersection: j007
  - id: "c017"
    class: corridor
    position: [-5.8733, -8.1488]
    intersection: j007
  - id: "c018"
    class: corridor
    position: [-12.6391, -8.1488]
    intersection: j008
  - id: "c019"
    class: corridor
    position: [-13.4704, -6.7857]
    intersection: j008
  - id: "c020"
    class: corridor
    position: [14.359, 1.8381]
    intersection: j009
  - id: "c021"
    class: corridor
    position: [15.291, 0.9811]
    intersection: j009
  - id: "c022"
    class: corridor
    position: [13.427, 0.9811]
    intersection: j009
  - id: "c023"
    class: corridor
    position: [14.359, 0.1242]
    intersection: j009
  - id: "c024"
    class: corridor
    position: [19.7672, 0.9811]
    intersection: j010
  - id: "c025"
    class: corridor
    position: [20.5468, 0.1242]
    intersection: j010
  - id: "c026"
    class: corridor
    position: [20.5468, 1.8381]
    intersection: j010
  - id: "c027"
    class: corridor
    position: [14.359, -7.6471]
    intersection: j011
  - id: "c028"
    class: corridor
    position: [14.359, -5.7888]
    intersection: j011
  - id: "c029"
    class: corridor
    position: [13.427, -6.718]
    intersection: j011
  - id: "c030"
    class: corridor
    position: [7.7849, -18.1555]
    intersection: j012
  - id: "c031"
    class: corridor
    position: [9.5978, -18.1555]
    intersection: j012
  - id: "c032"
    class: corridor
    position: [8.6914, -17.2236]
    intersection: j012
  - id: "c033"
    class: corridor
    position: [-13.4704, -1.8305]
    intersection: j013
  - id: "c034"
    class: corridor
    position: [-13.4704, -0.24]
    intersection: j013
  - id: "c035"
    class: corridor
    position: [-12.6391, -1.0353]
    intersection: j013
  - id: "c036"
    class: corridor
    position: [-5.1194, -1.0353]
    intersection: j014
  - id: "c037"
    class: corridor
    position: [-3.7179, -1.0353]
    intersection: j014
  - id: "c038"
    class: corridor
    position: [-4.4186, -0.24]
    intersection: j014
  - id: "c039"
    class: corridor
    position: [9.2511, 21.9782]
    intersection: j015
  - id: "c040"
    class: corridor
    position: [7.4679, 21.9782]
    intersection: j015
  - id: "c041"
    class: corridor
    position: [8.3595, 21.0462]
    intersection: j015
regions:
  - split: train
    polygon: [[-25, -26.7], [-25, 9.343], [25, 9.343], [25, -26.7]]
  - split: test
    polygon: [[-25, 9.343], [-25, 29], [25, 29], [25, 9.343]]
