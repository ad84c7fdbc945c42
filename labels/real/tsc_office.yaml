# Labels of the TSC office map (tsc20160523.pgm, STRANDS year-3 deployment at Transport
# Systems Catapult, Milton Keynes), hand-labelled by eye on rendered crops
# (navfeat map render --crop ... --scale 4..16 --grid 0.5 --ids) and pixel dumps
# (docs/labels.md). The whole map was walked in crops; jambs were read from the pixels
# (wall ends on the wall centreline).
# Hints: the 4 door edges of the STRANDS topological map (tsc_y3_final.tplg, via the
# unverified doors_from_topological_map.json in ../shared/real-maps/tsc_office_real/).
# Checked on the map: CorpLock and SuppLock are the two doors of the airlock in the
# passage between the west wing and the middle block; both are drawn closed across their
# openings (d1, d2). Dropped: CorpTransWP1-WP2 (open floor, no wall or doorway at the edge)
# and NarrowGlass1-2 (the edge runs along a 1.2 m wide passage between a glass wall and a
# wall; it crosses no wall, so no doorway to label).
# Not labelled: the open desk bays (alcoves open over their full width), the bays and
# glass frontages of the open-plan areas, a dotted (glass) wall in front of the north
# room of the east block where no door gap can be told apart, and building exits in the
# glass facades. The map has no corridor intersections (the passages open into halls at
# their ends), so there are no corridor labels.
version: 1
map: ../../maps/real/tsc_office.yaml
features:
  # SuppLock: west door of the airlock passage, panel drawn (double line) across the
  # opening between the pillar (north) and the wall stub (south); room = the airlock
  # passage to the east.
  - id: d1
    class: closed_room
    position: [-39.33, -12.75]
    door: {jamb_a: [-39.33, -12.3], jamb_b: [-39.33, -13.2], room: left, panel_in_map: true}
  # CorpLock: east door of the airlock lobby, thin panel line across the opening between
  # the wall stubs at y -12.1 and -13.45; room = the airlock lobby to the west.
  - id: d2
    class: closed_room
    position: [-29.9, -12.775]
    door: {jamb_a: [-29.9, -12.1], jamb_b: [-29.9, -13.45], room: right, panel_in_map: true}
  # small room west of the middle block's hall (x -29.9..-26.75, y -9.2..-11.75), seen
  # only through this opening (ray fan); 1.18 m in the east wall line.
  - id: d3
    class: open_room
    position: [-26.75, -9.84]
    door: {jamb_a: [-26.75, -9.25], jamb_b: [-26.75, -10.43], room: right}
  # two small rooms on the east side of the west wing (x -42.35..-40.3), glass outer
  # wall (rays run through them), seen from the wing through their open doors.
  # uncertain: narrow (0.67 m) and the room is only seen through the gap
  - id: d4
    class: open_room
    position: [-42.35, -22.085]
    door: {jamb_a: [-42.35, -21.75], jamb_b: [-42.35, -22.42], room: left}
  - id: d5
    class: open_room
    position: [-42.32, -24.1]
    door: {jamb_a: [-42.32, -23.65], jamb_b: [-42.32, -24.55], room: left}
regions:
  # cut across the map's longer (y) side at y = -17, where there are no labels
  - split: train
    polygon: [[-75.4, -17.0], [11.1, -17.0], [11.1, 36.1], [-75.4, 36.1]]
  - split: test
    polygon: [[-75.4, -54.44], [11.1, -54.44], [11.1, -17.0], [-75.4, -17.0]]
