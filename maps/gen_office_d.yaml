image: gen_office_d.pgm
mode: trinary
resolution: 0.05
origin: [-31, -24, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
