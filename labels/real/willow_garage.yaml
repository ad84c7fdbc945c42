# Labels of the Willow Garage map (willow-full-0.05.pgm), checked by eye on rendered crops
# (docs/labels.md). Door candidates: the unverified doorway list derived from the Area
# Graph segmentation of the IPA copy (lab_e.png, registered onto this map: flipped
# vertically, scale 1.334, offset (11, -6) px); jambs refined on this map as the narrowest
# free gap between wall ends, then every door checked on crops. Dropped: candidates that
# are not doorways (wide openings, segment splits, faint glass-like walls).
# Corridor labels were placed by hand at the mouths of the corridor branches.
version: 1
map: ../../maps/real/willow_garage.yaml
features:
  - {id: willow_d0, class: open_room, position: [10.323, 5.093], door: {jamb_a: [9.948, 5.093], jamb_b: [10.698, 5.093], room: right}}
  - {id: willow_d1, class: open_room, position: [20.283, 4.999], door: {jamb_a: [19.908, 4.999], jamb_b: [20.658, 4.999], room: right}}
  - {id: willow_d2, class: open_room, position: [4.298, 5.263], door: {jamb_a: [3.948, 5.263], jamb_b: [4.648, 5.263], room: right}}
  - {id: willow_d3, class: open_room, position: [8.732, 4.969], door: {jamb_a: [8.157, 4.969], jamb_b: [9.307, 4.969], room: right}}
  - {id: willow_d4, class: open_room, position: [22.582, 5.233], door: {jamb_a: [22.107, 5.233], jamb_b: [23.057, 5.233], room: right}}
  - {id: willow_d5, class: open_room, position: [26.519, 5.156], door: {jamb_a: [26.144, 5.156], jamb_b: [26.894, 5.156], room: right}}
  - {id: willow_d8, class: open_room, position: [43.978, 5.686], door: {jamb_a: [43.603, 5.686], jamb_b: [44.353, 5.686], room: right}}
  - {id: willow_d9, class: open_room, position: [51.261, 5.503], door: {jamb_a: [50.861, 5.503], jamb_b: [51.661, 5.503], room: right}}
  - {id: willow_d13, class: open_room, position: [48.492, 5.353], door: {jamb_a: [48.142, 5.353], jamb_b: [48.842, 5.353], room: right}}
  - {id: willow_d14, class: open_room, position: [45.680, 9.268], door: {jamb_a: [45.305, 9.268], jamb_b: [46.055, 9.268], room: left}}
  - {id: willow_d15, class: open_room, position: [51.909, 11.205], door: {jamb_a: [51.909, 10.805], jamb_b: [51.909, 11.605], room: right}}
  - {id: willow_d17, class: open_room, position: [34.417, 12.312], door: {jamb_a: [34.417, 11.912], jamb_b: [34.417, 12.712], room: left}}
  - {id: willow_d20, class: open_room, position: [9.546, 16.392], door: {jamb_a: [8.996, 16.392], jamb_b: [10.096, 16.392], room: right}}
  - {id: willow_d21, class: open_room, position: [51.719, 19.651], door: {jamb_a: [51.719, 19.151], jamb_b: [51.719, 20.151], room: right}}
  - {id: willow_d23, class: open_room, position: [12.956, 20.735], door: {jamb_a: [12.956, 20.360], jamb_b: [12.956, 21.110], room: left}}
  - {id: willow_d24, class: open_room, position: [21.778, 20.581], door: {jamb_a: [21.778, 20.206], jamb_b: [21.778, 20.956], room: right}}
  - {id: willow_d25, class: open_room, position: [13.133, 22.007], door: {jamb_a: [13.133, 21.607], jamb_b: [13.133, 22.407], room: left}}
  - {id: willow_d27, class: open_room, position: [22.014, 24.280], door: {jamb_a: [22.014, 23.905], jamb_b: [22.014, 24.655], room: right}}
  - {id: willow_d29, class: open_room, position: [21.934, 28.975], door: {jamb_a: [21.934, 28.550], jamb_b: [21.934, 29.400], room: right}}
  - {id: willow_d31, class: open_room, position: [18.197, 30.799], door: {jamb_a: [17.797, 30.799], jamb_b: [18.597, 30.799], room: left}}
  - {id: willow_d32, class: open_room, position: [21.173, 31.102], door: {jamb_a: [20.798, 31.102], jamb_b: [21.548, 31.102], room: left}}
  - {id: willow_d33, class: open_room, position: [13.861, 31.216], door: {jamb_a: [13.461, 31.216], jamb_b: [14.261, 31.216], room: left}}
  - {id: willow_d35, class: open_room, position: [45.233, 31.928], door: {jamb_a: [45.233, 31.453], jamb_b: [45.233, 32.403], room: left}}
  - {id: willow_d37, class: open_room, position: [34.832, 34.791], door: {jamb_a: [34.457, 34.791], jamb_b: [35.207, 34.791], room: left}}
  - {id: willow_d41, class: open_room, position: [16.354, 37.962], door: {jamb_a: [15.954, 37.962], jamb_b: [16.754, 37.962], room: right}}
  - {id: willow_d42, class: open_room, position: [15.157, 37.882], door: {jamb_a: [14.757, 37.882], jamb_b: [15.557, 37.882], room: right}}
  - {id: willow_d46, class: open_room, position: [48.174, 39.941], door: {jamb_a: [48.174, 39.391], jamb_b: [48.174, 40.491], room: right}}
  - {id: willow_d47, class: open_room, position: [33.419, 41.084], door: {jamb_a: [33.044, 41.084], jamb_b: [33.794, 41.084], room: right}}
  - {id: willow_d48, class: open_room, position: [34.550, 41.137], door: {jamb_a: [34.200, 41.137], jamb_b: [34.900, 41.137], room: right}}
  - {id: willow_d49, class: open_room, position: [12.747, 40.977], door: {jamb_a: [12.397, 40.977], jamb_b: [13.097, 40.977], room: left}}
  - {id: willow_d50, class: open_room, position: [42.089, 41.271], door: {jamb_a: [41.639, 41.271], jamb_b: [42.539, 41.271], room: right}}
  - {id: willow_d51, class: open_room, position: [18.847, 41.104], door: {jamb_a: [18.497, 41.104], jamb_b: [19.197, 41.104], room: left}}
  - {id: willow_d52, class: open_room, position: [11.570, 41.044], door: {jamb_a: [11.245, 41.044], jamb_b: [11.895, 41.044], room: left}}
  - {id: willow_d54, class: open_room, position: [34.581, 42.625], door: {jamb_a: [34.206, 42.625], jamb_b: [34.956, 42.625], room: left}}
  - {id: willow_d55, class: open_room, position: [26.147, 42.338], door: {jamb_a: [25.647, 42.338], jamb_b: [26.647, 42.338], room: left}}
  - {id: willow_d57, class: open_room, position: [27.228, 42.478], door: {jamb_a: [26.853, 42.478], jamb_b: [27.603, 42.478], room: left}}
  - {id: willow_d58, class: open_room, position: [38.940, 43.091], door: {jamb_a: [38.340, 43.091], jamb_b: [39.540, 43.091], room: left}}
  - {id: willow_d59, class: open_room, position: [42.034, 42.851], door: {jamb_a: [41.659, 42.851], jamb_b: [42.409, 42.851], room: left}}
  - {id: willow_d60, class: open_room, position: [40.885, 42.755], door: {jamb_a: [40.510, 42.755], jamb_b: [41.260, 42.755], room: left}}
  # T-junction: bottom corridor and the hall going north
  - {id: willow_x_bottom_w, class: corridor, position: [15.05, 6.03], intersection: willow_x_bottom}
  - {id: willow_x_bottom_e, class: corridor, position: [19.55, 6.03], intersection: willow_x_bottom}
  - {id: willow_x_bottom_n, class: corridor, position: [17.3, 6.9], intersection: willow_x_bottom}
  # middle corridor with the corridors going north at x 13.7 and x 20.75 and the hall going south
  - {id: willow_x_middle_w, class: corridor, position: [12.95, 17.4], intersection: willow_x_middle}
  - {id: willow_x_middle_n1, class: corridor, position: [13.7, 18.45], intersection: willow_x_middle}
  - {id: willow_x_middle_s, class: corridor, position: [17.8, 16.45], intersection: willow_x_middle}
  - {id: willow_x_middle_n2, class: corridor, position: [20.75, 18.45], intersection: willow_x_middle}
  - {id: willow_x_middle_e, class: corridor, position: [20.86, 17.45], intersection: willow_x_middle}
  # middle corridor meets the corridor going south at x 35.4 (east: open-plan office)
  - {id: willow_x_east_w, class: corridor, position: [35.48, 17.4], intersection: willow_x_east}
  - {id: willow_x_east_s, class: corridor, position: [35.4, 16.4], intersection: willow_x_east}
  # top corridor bends round the room block at x 23-30 (south-east: opening to the atrium)
  - {id: willow_x_top_w, class: corridor, position: [20.3, 39.5], intersection: willow_x_top}
  - {id: willow_x_top_e, class: corridor, position: [23.0, 41.65], intersection: willow_x_top}
  # top corridor meets the north-south corridor at x 45-48
  - {id: willow_x_northeast_w, class: corridor, position: [45.05, 42.03], intersection: willow_x_northeast}
  - {id: willow_x_northeast_n, class: corridor, position: [46.6, 42.9], intersection: willow_x_northeast}
  - {id: willow_x_northeast_s, class: corridor, position: [46.4, 41.2], intersection: willow_x_northeast}
