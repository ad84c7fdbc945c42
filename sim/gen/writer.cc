#include "sim/gen/writer.h"

#include <cstdio>
#include <filesystem>

#include "common/map/map_io.h"

namespace navfeat::sim::gen {

WrittenFiles WriteGenerated(GeneratedMap generated, const std::string& name,
                            const std::string& map_dir, const std::string& labels_dir) {
  namespace fs = std::filesystem;
  WrittenFiles out;
  out.map_yaml = (fs::path(map_dir) / (name + ".yaml")).string();
  out.labels_yaml = labels_dir.empty() ? (fs::path(map_dir) / (name + ".labels.yaml")).string()
                                       : (fs::path(labels_dir) / (name + ".yaml")).string();
  fs::create_directories(map_dir);
  const fs::path label_folder = fs::path(out.labels_yaml).parent_path();
  if (!label_folder.empty()) fs::create_directories(label_folder);
  common::map::SaveMap(generated.grid, out.map_yaml);
  generated.labels.map = fs::relative(fs::absolute(out.map_yaml),
                                      fs::absolute(label_folder.empty() ? "." : label_folder))
                             .generic_string();
  common::map::SaveLabels(generated.labels, out.labels_yaml);
  return out;
}

std::vector<DefaultMap> DefaultMaps() {
  // Seeds picked by looking at the renders (docs/generator.md): together they cover every
  // style, L / T / X / odd-angled junctions, halls, and clean to rough SLAM looks.
  auto make = [](const char* name, uint64_t seed, const char* style, double sx, double sy,
                 double yaw_deg, SplitMode split) {
    DefaultMap m;
    m.name = name;
    m.options.seed = seed;
    m.options.style = style;
    m.options.size_m = Vec2(sx, sy);
    m.options.yaw_deg = yaw_deg;
    m.options.split = split;
    // The shipped maps were drawn with the first recess rate; pinned so they stay the same
    // bytes (new maps default to the rate measured on real maps, building.h).
    m.options.recesses_per_m = 0.06;
    return m;
  };
  using enum SplitMode;
  return {
      make("gen_office_a", 25, "office", 58, 44, 0, kTrain),
      make("gen_campus_a", 21, "campus", 54, 46, 0, kTrain),
      make("gen_hall_a", 15, "hall", 54, 46, 0, kTest),
      make("gen_office_b", 13, "office", 54, 46, 90, kRegions),
      make("gen_office_c", 22, "office", 44, 40, 35, kRegions),
      make("gen_hall_b", 12, "hall", 46, 40, 340, kRegions),
      make("gen_campus_b", 15, "campus", 44, 40, 15, kRegions),
      make("gen_office_d", 21, "office", 58, 44, 0, kRegions),
  };
}

std::string Summary(const GeneratedMap& g) {
  const GenStats& s = g.stats;
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "%s %dx%d cells (%.1f x %.1f m), yaw %.1f deg, noise %.2f: %d closed_room, "
                "%d open_room, %d corridor; junctions L%d T%d X%d other%d hall%d, %d dead ends, "
                "%d rooms, %d alcoves, %d recesses",
                ToString(s.style), g.grid.width(), g.grid.height(), g.grid.width_m(),
                g.grid.height_m(), s.yaw_deg, s.noise, s.closed_doors, s.open_doors,
                s.corridor_labels, s.l_junctions, s.t_junctions, s.x_junctions, s.other_junctions,
                s.hall_junctions, s.dead_ends, s.rooms, s.alcoves, s.recesses);
  std::string out = buf;
  if (s.furniture_groups > 0)
    out += ", " + std::to_string(s.furniture_groups) + " furniture groups";
  return out;
}

}  // namespace navfeat::sim::gen
