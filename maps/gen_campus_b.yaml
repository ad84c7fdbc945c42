image: gen_campus_b.pgm
mode: trinary
resolution: 0.05
origin: [-26.6, -20.9, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
