# Labels of Freiburg building 101 (freiburg-101_0.05.pgm, rendered from the corrected CARMEN
# log, see ../../maps/real/freiburg101.yaml), labelled by eye on rendered crops (navfeat map
# render --crop ... --scale 6-10 --grid 0.5 --ids; docs/labels.md); jambs measured from the
# pixel values (wall-end faces to +-0.03 m). No hint list exists for this map (the source has
# only a preview image); the robot's corrected poses from the log were overlaid to see which
# openings it drove through (the room at x -5.4..4.3, y -1..1.7 where the log starts: it
# leaves and re-enters it through both labelled doorways d3 and d4).
# The map is mostly one large hall (6-13 m wide) with an open north-west branch, a north
# alcove, an open cafeteria-like area at the east end and a dead-end passage (x 7.9..9.2,
# y -5.4..1.6) opening into the hall: no corridor-to-corridor intersection exists, so there
# are no corridor labels (docs/labels.md: none where a corridor opens into a hall).
# Dropped (not labelled): the 3.3 m opening of the north alcove (x -12.8..-9.5, y ~11.4) and
# the 2.5 m open niche at x 11.5..14 (too wide, not doors); the 1.7 m gap at x -28.7..-27.0,
# y 2.5 (no continuous wall west of it, dotted line across it); the 0.3 m slit at x 4.55..4.85,
# y 0.9 with a room seen through it (too narrow; perhaps a door ajar); the irregular stubs of
# the south-west boundary (x -37..-29, y 0..5) and the window fans at both ends; a possible
# set-back on the east wall of the dead-end passage at y -2.0..-2.8 (not door-shaped enough).
# hinge, swing and panel_angle_deg keep their defaults (a scan map does not show them).
version: 1
map: ../../maps/real/freiburg101.yaml
regions:
  # cut across the long (x) side at x = -8.5, in the open hall, far from every label
  - split: train
    polygon: [[-8.5, -16.37], [42.46, -16.37], [42.46, 29.525], [-8.5, 29.525]]
  - split: test
    polygon: [[-59.338, -16.37], [-8.5, -16.37], [-8.5, 29.525], [-59.338, 29.525]]
features:
  # South wall of the hall, door at the back of a 2 m wide, 0.6 m deep niche (room to the
  # south, seen through it by the laser fans).
  # uncertain: a detached 0.3 m blob sits in the opening (x -21.09..-20.74), leaving a 0.7 m
  # and a 0.33 m gap; labelled as one doorway between the wall ends (perhaps a 1.5-leaf door
  # with the narrow leaf's edge seen); the passable 0.7 m gap alone would be centred at -21.44.
  - id: d1
    class: open_room
    position: [-21.115, 1.85]
    door: {jamb_a: [-21.79, 1.85], jamb_b: [-20.44, 1.85], room: right}
  # South wall, second niche door of the same kind (room to the south).
  # uncertain: same detached blob (x -12.69..-12.29) in the opening, gaps 0.7 m and 0.3 m;
  # labelled between the wall ends; the passable 0.7 m gap alone would be centred at -13.04.
  - id: d2
    class: open_room
    position: [-12.69, 1.52]
    door: {jamb_a: [-13.395, 1.52], jamb_b: [-11.985, 1.52], room: right}
  # West doorway of the room where the log starts (room to the south); the robot passes it
  # twice at x ~ -4.4.
  # uncertain: a small blob (x -4.09..-3.89) stands in the opening (gaps 0.97 m and 0.3 m),
  # the same pattern as d1/d2; labelled between the wall ends.
  - id: d3
    class: open_room
    position: [-4.32, 1.22]
    door: {jamb_a: [-5.06, 1.22], jamb_b: [-3.58, 1.22], room: right}
  # East doorway of the same room (room to the south-west); the robot passes it four times.
  - id: d4
    class: open_room
    position: [3.835, 0.97]
    door: {jamb_a: [3.36, 0.97], jamb_b: [4.31, 0.97], room: right}
  # East wall of the dead-end passage: a door-shaped 0.85 m set-back (0.2 m deep, the
  # closed leaf) with the walled, unexplored room x 9.4..11.5 behind it.
  - id: d5
    class: closed_room
    position: [9.2, -0.095]
    door: {jamb_a: [9.2, 0.33], jamb_b: [9.2, -0.52], room: left, room_mapped: false}
