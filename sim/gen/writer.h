// Writing a generated map: <map_dir>/<name>.yaml + .pgm through common::map::SaveMap (ROS
// map_server format) and its labels through common::map::SaveLabels, at
// <labels_dir>/<name>.yaml (or <map_dir>/<name>.labels.yaml without a labels folder),
// with `map:` the map's YAML relative to the labels file's folder. The shipped default
// maps (scripts/make-default-maps) are listed here too.
#ifndef NAVFEAT_SIM_GEN_WRITER_H_
#define NAVFEAT_SIM_GEN_WRITER_H_

#include <string>
#include <vector>

#include "sim/gen/building.h"

namespace navfeat::sim::gen {

struct WrittenFiles {
  std::string map_yaml, labels_yaml;
};

WrittenFiles WriteGenerated(GeneratedMap generated, const std::string& name,
                            const std::string& map_dir, const std::string& labels_dir);

struct DefaultMap {
  std::string name;
  GenOptions options;
};
// The shipped maps: 2 train-only, 1 test-only, 5 split into train and test regions.
std::vector<DefaultMap> DefaultMaps();

// One line: style, size and label counts.
std::string Summary(const GeneratedMap& g);

}  // namespace navfeat::sim::gen

#endif  // NAVFEAT_SIM_GEN_WRITER_H_
