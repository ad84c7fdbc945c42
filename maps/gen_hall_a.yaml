image: gen_hall_a.pgm
mode: trinary
resolution: 0.05
origin: [-29, -24.6, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
