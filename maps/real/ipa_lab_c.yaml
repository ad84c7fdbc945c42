# IPA room-segmentation benchmark, real map "lab_c": an unidentified office floor
# (corridor with rooms on both sides; real SLAM-style map as re-saved by Bormann et al.).
# Source: https://github.com/ipa320/ipa_coverage_planning (commit f8a1dae4a09693f36a84fd92b6f9772d4c6faff1),
# ipa_room_segmentation/common/files/test_maps/lab_c.png. Licence (package.xml of
# ipa_room_segmentation): "LGPL for academic and non-commercial use; for commercial use,
# please contact Fraunhofer IPA" (no LICENSE file in the repository); see SOURCE.md.
# The image is third-party data and is not committed: it is read from ../shared beside the
# repository. The source ships no YAML: 0.05 m/px is the IPA code's default for its test
# maps (not stated per map), origin (0, 0, 0). Pixels: 0 = occupied, 255 = free,
# 128 = unknown; with the map_server default thresholds below 128 comes out unknown
# (p = 0.50) and the scattered anti-aliased greys split at 89 / 205 (checked with
# `navfeat map render`).
image: ../../../shared/real-maps/ipa_lab_c_real/lab_c.png
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
