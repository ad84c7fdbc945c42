# AAF elder-care home, Vienna: Haus der Barmherzigkeit (STRANDS project, year-4 deployment).
# Source: https://github.com/goldleaf3i/declutter-reconstruct (commit ae0149d4),
# MAPFILES/MAPS/strands_maps/strands_maps/aaf_y4/maps/y4_aaf-cropped.yaml + y4_aaf-cropped.pgm,
# repository MIT (Copyright (c) 2020 goldleaf3i); the map itself comes from the STRANDS AAF
# deployment and carries no separate licence statement (see SOURCE.md).
# This is that YAML with the image path pointing into ../shared (not committed). The PGM uses
# the ROS greys (0 occupied, 205 unknown, 254 free), so the source thresholds are kept.
image: ../../../shared/real-maps/aaf_carehome_real/y4_aaf-cropped.pgm
resolution: 0.05
origin: [-39.849999999999994, -77.95, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
