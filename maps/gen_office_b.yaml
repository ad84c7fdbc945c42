image: gen_office_b.pgm
mode: trinary
resolution: 0.05
origin: [-25, -26.7, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
