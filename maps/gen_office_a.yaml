image: gen_office_a.pgm
mode: trinary
resolution: 0.05
origin: [-30, -21.3, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
