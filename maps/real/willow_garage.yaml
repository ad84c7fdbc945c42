# Willow Garage office building, Menlo Park: the map of ROS navigation_stage at 0.05 m/px.
# Source: https://github.com/ros-planning/navigation_tutorials (commit 115e46ec),
# navigation_stage/stage_config/maps/willow-full-0.05.pgm, BSD licence (see SOURCE.md).
# The image is third-party data and is not committed: it is read from ../shared beside
# the repository. Origin: navigation_stage passes no origin, so the map's lower-left
# corner is (0, 0).
image: ../../../shared/real-maps/willow_garage_real/willow-full-0.05.pgm
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
