# Labels of the G4S office map (g4s_y2), hand-checked on rendered crops (docs/labels.md).
# Door candidates came from the STRANDS topological map (doorPassing edges, unverified);
# jambs were found as the narrowest free constriction across each edge and then checked by
# eye. Dropped: the doorPassing edge WayPoint2-WayPoint14, whose crossing lies on a
# continuous wall in this map (no doorway visible).
version: 1
map: ../../maps/real/g4s_office.yaml
features:
  # into the big south-west room (charging station)
  - id: g4s_e1
    class: open_room
    position: [3.0, 3.396]
    door: {jamb_a: [3.248, 3.194], jamb_b: [2.752, 3.597], room: left}
  # north-west room (waypoints 12/13)
  - id: g4s_e18
    class: open_room
    position: [5.255, 7.228]
    door: {jamb_a: [5.035, 6.955], jamb_b: [5.474, 7.5], room: left}
  # north-west room (waypoints 18/19)
  - id: g4s_e13
    class: open_room
    position: [7.85, 10.201]
    door: {jamb_a: [8.01, 10.495], jamb_b: [7.69, 9.907], room: right}
  # north room (waypoints 21/22); the map shows the panel closed across the doorway
  - id: g4s_e15
    class: closed_room
    position: [8.72, 11.25]
    door: {jamb_a: [8.32, 10.88], jamb_b: [9.12, 11.62], room: left, panel_in_map: true, panel_angle_deg: 0}
  # north-west room (waypoints 25/26)
  - id: g4s_e16
    class: open_room
    position: [11.512, 14.311]
    door: {jamb_a: [11.769, 14.549], jamb_b: [11.255, 14.073], room: right}
  # north-west room, SW of the divider at (15.8, 19.4)
  - id: g4s_e9
    class: open_room
    position: [15.399, 18.774]
    door: {jamb_a: [15.198, 18.506], jamb_b: [15.6, 19.042], room: left}
  # north-west room, NE of the divider at (15.8, 19.4)
  - id: g4s_e8
    class: open_room
    position: [16.348, 19.812]
    door: {jamb_a: [16.594, 20.047], jamb_b: [16.102, 19.577], room: right}
  # north-west room at the north-east end
  - id: g4s_e7
    class: open_room
    position: [21.699, 26.17]
    door: {jamb_a: [21.943, 26.385], jamb_b: [21.455, 25.955], room: right}
  # L-junction at the south-west end of the main corridor: the north-west corridor
  # (towards waypoint 10) meets the north-east main corridor.
  - {id: g4s_j1_nw, class: corridor, position: [1.93, 5.5], intersection: g4s_j1}
  - {id: g4s_j1_ne, class: corridor, position: [4.45, 4.85], intersection: g4s_j1}
