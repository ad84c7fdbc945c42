// `navfeat sim render`: a picture of a recorded run — the map (free white, occupied
// black, unknown grey), this run's door panels (open orange, closed red), its labels
// (closed room green, open room blue, corridor purple, common/map/render.h colours), the
// planned path (thin yellow, from trajectory.yaml if present), the true trajectory (green), the
// odometry trajectory (blue), a few laser scans drawn from the true pose (red hits, the robot's
// footprint at that pose), collisions (magenta x). North up: grid row iy is drawn at image row (top
// - iy); world points go through OccupancyGrid::WorldToGrid (common/map/grid.h). The view is the
// paths' bounding box plus a margin, clipped to the map.
#ifndef NAVFEAT_SIM_RUN_RENDER_H_
#define NAVFEAT_SIM_RUN_RENDER_H_

#include <opencv2/core.hpp>
#include <string>

namespace navfeat::sim::run {

struct RenderRunOptions {
  double pixels_per_m = 0.0;  // 0: fit the longer side into max_side_px
  int max_side_px = 1600;
  int num_scans = 8;  // spread evenly over the run
  double margin_m = 2.0;
};

// Reads the run folder (recorder.h). Throws common::Error naming the file at fault.
cv::Mat RenderRun(const std::string& run_dir, const RenderRunOptions& options = {});

}  // namespace navfeat::sim::run

#endif  // NAVFEAT_SIM_RUN_RENDER_H_
