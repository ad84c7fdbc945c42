# Labels of the AAF elder-care home map (STRANDS year 4, y4_aaf-cropped.pgm), placed by hand
# on rendered crops (navfeat map render --grid 0.5 --ids) and measured on the image cells
# (wall faces read as the first/last occupied cell across each corridor), docs/labels.md.
# Hints: the STRANDS topological map aaf_y4.tpl has waypoints only (no door edges); it was
# used just to see where the robot drove (all waypoints lie in corridors and halls).
# Corridor labels: the clean corridor ladder in the south wing (5 intersections) and the
# three corners/junctions of the north loop. Left out: the junctions in the central
# entrance/cafeteria area and in the lift lobbies (x -8..-3, y -40..-28) and the NW of the
# south loop (corridors open into halls there, no clear mouths); the north branch at the
# NE junction (x -5..-0.5, y 53..57.7 is a short hall/vestibule, not a corridor).
# Doors: the patient-room doors are closed and NOT drawn as panels; the corridor walls show
# only irregular set-backs (no clear door shape), so no closed_room labels were written.
# Only clearly visible openings into a mapped room are labelled.
# A test/train split is given by two regions cut across the map at y = -20 (no labels in
# -61 < y < 12).
version: 1
map: ../../maps/real/aaf_carehome.yaml
features:
  # --- north loop, SW corner (-33, 13): west corridor (x -33.9..-31.7) meets the south
  # corridor (y 11.85..14.05 west, widened to 14.95 in front of the room at x -31.5..-27.8)
  - {id: x8_n, class: corridor, position: [-32.8, 14.5], intersection: x8}
  - {id: x8_w, class: corridor, position: [-33.9, 12.95], intersection: x8}
  # uncertain: the south corridor is widened (north wall y 14.95) between x -31.7 and -27.8; mouth taken at the west corridor's east corner
  - {id: x8_e, class: corridor, position: [-31.7, 13.4], intersection: x8}
  # room north of the widened corridor: an opening x -31.2..-29.6 in the wall y 14.95 split
  # by a small occupied post at x -30.5..-30.3, labelled as two openings
  # uncertain: the post may be a mid-post of one double door (or an object), then this is one 1.6 m doorway
  - id: d1
    class: open_room
    position: [-30.85, 14.97]
    door: {jamb_a: [-31.2, 14.97], jamb_b: [-30.5, 14.97], room: left}
  # uncertain: second half of the opening above (see d1)
  - id: d2
    class: open_room
    position: [-29.95, 14.97]
    door: {jamb_a: [-30.3, 14.97], jamb_b: [-29.6, 14.97], room: left}
  # --- north loop, NW corner: west corridor (x -33.4..-31.05) T-junction with the top
  # corridor (y 50.25..52.8); west wall runs on (alcove x -35..-33.3, y 53.6..55.65 ignored)
  - {id: x6_n, class: corridor, position: [-31.85, 52.85], intersection: x6}
  - {id: x6_s, class: corridor, position: [-32.22, 50.9], intersection: x6}
  - {id: x6_e, class: corridor, position: [-30.9, 51.55], intersection: x6}
  # --- north loop, NE corner: top corridor (y 50.3..52.4) meets the east corridor
  # (x -4.35..-1.5) and the east stub (y 49.2..52.35); the north opening is a vestibule (not labelled)
  - {id: x7_w, class: corridor, position: [-4.5, 51.35], intersection: x7}
  - {id: x7_s, class: corridor, position: [-2.93, 49.72], intersection: x7}
  - {id: x7_e, class: corridor, position: [-1.5, 50.78], intersection: x7}
  # --- south wing ladder, west corridor (x -35.0..-32.9): upper corridor east (y -65.15..-63.25),
  # west stub (y -67.9..-65.9), lower corridor east (y -71.0..-69.0), staggered: one intersection
  # uncertain: an alcove (x -32.9..-30.6, y -63.25..-61.4) sits in the NE corner; x1_n and x1_e1 ignore it
  - {id: x1_n, class: corridor, position: [-33.95, -63.1], intersection: x1}
  - {id: x1_e1, class: corridor, position: [-32.9, -64.2], intersection: x1}
  - {id: x1_w, class: corridor, position: [-35.1, -66.9], intersection: x1}
  - {id: x1_e2, class: corridor, position: [-32.95, -69.98], intersection: x1}
  - {id: x1_s, class: corridor, position: [-34.18, -71.0], intersection: x1}
  # --- connector x -19.05..-17.25 between the upper and the lower corridor: two T-junctions
  - {id: x2_w, class: corridor, position: [-19.05, -64.2], intersection: x2}
  - {id: x2_e, class: corridor, position: [-17.25, -64.2], intersection: x2}
  - {id: x2_s, class: corridor, position: [-18.15, -65.15], intersection: x2}
  - {id: x3_n, class: corridor, position: [-18.15, -69.05], intersection: x3}
  - {id: x3_w, class: corridor, position: [-19.05, -70.03], intersection: x3}
  - {id: x3_e, class: corridor, position: [-17.25, -70.03], intersection: x3}
  # --- east corridor (x -5.85..-3.25 north, -6.3..-3.4 between the corridors): X with the
  # upper corridor and its east continuation (y -65.7..-62.45), T with the lower corridor
  - {id: x4_n, class: corridor, position: [-4.55, -62.9], intersection: x4}
  - {id: x4_e, class: corridor, position: [-3.3, -64.07], intersection: x4}
  - {id: x4_w, class: corridor, position: [-6.1, -64.33], intersection: x4}
  - {id: x4_s, class: corridor, position: [-4.85, -65.55], intersection: x4}
  - {id: x5_n, class: corridor, position: [-4.85, -69.35], intersection: x5}
  - {id: x5_w, class: corridor, position: [-6.2, -70.3], intersection: x5}
  - {id: x5_s, class: corridor, position: [-4.7, -71.3], intersection: x5}
regions:
  - split: train
    polygon: [[-39.845, -77.95], [15.2, -77.95], [15.2, -20], [-39.845, -20]]
  - split: test
    polygon: [[-39.845, -20], [15.2, -20], [15.2, 64.7], [-39.845, 64.7]]
