# University of Freiburg building 101: occupancy grid rendered at 0.05 m/px for this
# reference set from the corrected (SLAM-optimised) CARMEN log freiburg-101-corrected.log
# (Radish / Freiburg SLAM benchmark), as redistributed in https://github.com/acschaefer/ple
# (commit cfcb5a7f12a793b616357381a688cfcc26eed347), data/carmen/freiburg-101-corrected.log.gz.
# Repository GPL-3.0; the Radish logs are free for research use (cite the original authors).
# The image and this YAML's values come from ../shared/real-maps/radish_freiburg101_render/
# (freiburg-101_0.05.pgm + freiburg-101_0.05.yaml, see SOURCE.txt there); the image is
# third-party derived data and is not committed. Pixel values are ROS greys (0 occupied,
# 205 unknown, 254 free), so the map_server default thresholds apply unchanged.
image: ../../../shared/real-maps/radish_freiburg101_render/freiburg-101_0.05.pgm
resolution: 0.05
origin: [-59.338, -16.370, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
