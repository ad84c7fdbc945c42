# G4S Technology office, Tewkesbury UK (STRANDS project, year-2 deployment).
# Source: https://github.com/goldleaf3i/declutter-reconstruct (commit ae0149d4),
# MAPFILES/MAPS/strands_morse/g4s/g4s_y2.yaml + g4s_y2.pgm, repository MIT (see SOURCE.md).
# This is that YAML with the image path pointing into ../shared (not committed).
image: ../../../shared/real-maps/g4s_office_real/g4s_y2.pgm
resolution: 0.05
origin: [-6.299999999999997, -6.549999999999997, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
