// Local alignment of a simulated run's SLAM map with the world: where the SLAM map drifted
// (a long loop closed late, a featureless corridor), one rigid world_from_map for the whole
// run puts a feature that sits on its door in the SLAM map metres from the door's label,
// and scores SLAM error as detection error. Locally, around each place, the map is what the
// robot saw from its pose estimate there; so a point is taken between the frames by the
// pose pair of the scan nearest to it: for scan i with final SLAM pose S_i (map frame) and
// true pose T_i (world frame), world_from_map_i = T_i * S_i^-1; WorldFromMapAt(p_map) uses
// the scan whose S_i is nearest to p_map, MapFromWorldAt(p_world) the scan whose T_i is
// nearest to p_world (ties: the earlier scan). With no drift (S_i = G^-1 * T_i for one G)
// both equal the global alignment G.
//
// Frames: common/map/grid.h's world frame and the SLAM map frame (slam/slam.h), Pose2
// conventions (slam/pose2.h).
#ifndef NAVFEAT_INFER_ALIGNMENT_H_
#define NAVFEAT_INFER_ALIGNMENT_H_

#include <Eigen/Core>
#include <string>
#include <vector>

#include "slam/pose2.h"

namespace navfeat::infer {

using slam::Pose2;

// How features and labels of a simulated run are brought into one frame for scoring.
enum class Alignment {
  kLocal,   // per place, by the nearest scan's pose pair (LocalAlignment)
  kGlobal,  // one world_from_map for the run (the SLAM origin's: no drift correction)
};
// "local" | "global"; throws Error naming what was expected.
Alignment ParseAlignment(const std::string& text);
const char* ToString(Alignment a);

class LocalAlignment {
 public:
  // slam_map[i], true_world[i]: the final SLAM pose and the true pose of scan i. Throws
  // Error if they are empty or of different lengths.
  LocalAlignment(std::vector<Pose2> slam_map, std::vector<Pose2> true_world);

  Pose2 WorldFromMapAt(const Eigen::Vector2d& p_map) const;
  Pose2 MapFromWorldAt(const Eigen::Vector2d& p_world) const;

 private:
  static size_t Nearest(const std::vector<Pose2>& poses, const Eigen::Vector2d& p);
  std::vector<Pose2> slam_map_, true_world_;
};

}  // namespace navfeat::infer

#endif  // NAVFEAT_INFER_ALIGNMENT_H_
