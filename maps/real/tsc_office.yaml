# Transport Systems Catapult (TSC) office, Milton Keynes UK (STRANDS project, year-3
# deployment map tsc20160523; open-plan office).
# Source: https://github.com/goldleaf3i/declutter-reconstruct (commit ae0149d4),
# MAPFILES/MAPS/strands_maps/strands_maps/tsc_y3/maps/tsc20160523.yaml + tsc20160523.pgm,
# repository MIT (Copyright (c) 2020 goldleaf3i); the map itself comes from the STRANDS
# project's TSC deployment and carries no separate licence statement (see SOURCE.md).
# This is that YAML with the image path pointing into ../shared (not committed).
image: ../../../shared/real-maps/tsc_office_real/tsc20160523.pgm
resolution: 0.05
origin: [-75.4, -54.449999999999996, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
