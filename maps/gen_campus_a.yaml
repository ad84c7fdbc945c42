image: gen_campus_a.pgm
mode: trinary
resolution: 0.05
origin: [-29, -22.95, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
