image: gen_hall_b.pgm
mode: trinary
resolution: 0.05
origin: [-22.4, -22.7, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
