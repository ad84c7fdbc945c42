# Labels of the IPA real map lab_c (lab_c.png, 0.05 m/px), labelled by eye on rendered crops
# (`navfeat map render ... --crop ... --scale 10 --grid 0.5 --ids`, docs/labels.md) and
# measured on the pixels (jambs = the free/occupied edges of the wall ends, at the map_server
# thresholds, taken on the wall's centreline).
# Hints: the 16 doorway candidates derived from the Area Graph ground-truth segmentation
# (ipa_lab_c_real/doorways_derived_from_areagraph_gt.json, unverified); each was looked at.
# 9 of them are doorways and are labelled below (d1-d9; positions re-measured, not copied).
# Dropped hints (7): the four openings of the north rooms at x 8.7-19.2 (measured
# 2.05-2.4 m wide: the rooms' corridor fronts are missing in the map except short wall
# stubs, wider than a door and than the 2.0 m limit); the two 1.85 m / 2.15 m openings
# from the main corridor into the central hall (x 10.95-12.8 and 16.2-18.35 at y 12.0: a
# corridor opening into a hall, not a room door); the split between the main corridor and
# the open north-west room at x 5.9 (segment split, no wall on that side).
# No closed doors: no door panel is drawn anywhere in this map.
# Corridor labels: the only corridor junction is where the short (3.4 m) south spur
# x 6.1-7.9 leaves the main corridor; the main corridor's west end there opens into the
# north-west room, so that side gets no label (corridor opening into a room).
# Split: cut across the long (x) side at x = 16.83, through the wall stub between the two
# eastern south rooms; west = train (7 labels), east = test (4 labels).
version: 1
map: ../../maps/real/ipa_lab_c.yaml
features:
  # narrow north-west room, off the main corridor's north wall
  - id: d1
    class: open_room
    position: [7.075, 14.33]
    door: {jamb_a: [6.70, 14.33], jamb_b: [7.45, 14.33], room: left}
  # north-east room (desk/shelf rows inside), off the main corridor; 1.53 m wide opening
  # between the corner block and the corridor-side partition
  - id: d2
    class: open_room
    position: [21.115, 14.2]
    door: {jamb_a: [20.35, 14.2], jamb_b: [21.88, 14.2], room: left}
  # long east room (x 21.2-24.4, y 3-11.6), off the main corridor's south wall
  - id: d3
    class: open_room
    position: [21.825, 11.72]
    door: {jamb_a: [21.45, 11.72], jamb_b: [22.20, 11.72], room: right}
  # west room (x 2.6-6.0, y 9-11.8), off the south spur's west wall
  - id: d4
    class: open_room
    position: [5.98, 9.375]
    door: {jamb_a: [5.98, 8.95], jamb_b: [5.98, 9.80], room: left}
  # south-west room, at the south end of the spur
  - id: d5
    class: open_room
    position: [6.915, 8.82]
    door: {jamb_a: [6.45, 8.82], jamb_b: [7.38, 8.82], room: right}
  # room east of the central hall (x 18.4-21.1, y 7-11.7), in its west wall
  - id: d6
    class: open_room
    position: [18.42, 10.55]
    door: {jamb_a: [18.42, 10.0], jamb_b: [18.42, 11.1], room: right}
  # three rooms south of the central hall, in the hall's south wall
  - id: d7
    class: open_room
    position: [11.725, 6.83]
    door: {jamb_a: [11.20, 6.83], jamb_b: [12.25, 6.83], room: right}
  - id: d8
    class: open_room
    position: [16.135, 6.78]
    door: {jamb_a: [15.62, 6.78], jamb_b: [16.65, 6.78], room: right}
  - id: d9
    class: open_room
    position: [17.55, 6.77]
    door: {jamb_a: [17.00, 6.77], jamb_b: [18.10, 6.77], room: right}
  # uncertain: L-junction of the main corridor (east branch) and the short south spur
  # (1.8 m wide, 3.4 m long, ends at doors d4/d5); the corridor's west side here opens into
  # the north-west room and is not labelled. South mouth: line from the spur's west corner
  # post (6.10, 12.55) to its east corner (7.88, 12.0); east mouth: perpendicular x = 7.88.
  - {id: j1_s, class: corridor, position: [6.99, 12.27], intersection: j1}
  - {id: j1_e, class: corridor, position: [7.88, 13.08], intersection: j1}
regions:
  - split: train
    polygon: [[0, 0], [16.83, 0], [16.83, 21.65], [0, 21.65]]
  - split: test
    polygon: [[16.83, 0], [27.05, 0], [27.05, 21.65], [16.83, 21.65]]
