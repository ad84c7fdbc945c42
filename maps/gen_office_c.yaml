image: gen_office_c.pgm
mode: trinary
resolution: 0.05
origin: [-29.1, -23.9, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
