// Tuning knobs of the SLAM Options by name (`navfeat slam --set NAME=VALUE`, and the
// NAVFEAT_SLAM_SET variable of slam_benchmark): each name maps to one field of Options
// (slam.h documents their meaning and defaults).
#ifndef NAVFEAT_SLAM_TUNING_H_
#define NAVFEAT_SLAM_TUNING_H_

#include <string>
#include <vector>

#include "slam/slam.h"

namespace navfeat::slam {

// Applies each "NAME=VALUE"; an unknown name or a bad number throws common::Error naming
// the setting and listing the known names.
void ApplySets(const std::vector<std::string>& sets, Options* o);

// "a=1,b=2" -> {"a=1", "b=2"} (empty items skipped).
std::vector<std::string> SplitSets(const std::string& list);

}  // namespace navfeat::slam

#endif  // NAVFEAT_SLAM_TUNING_H_
