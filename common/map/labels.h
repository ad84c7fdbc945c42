// Labels: the annotation of one map — its navigation features (closed rooms, open
// rooms, corridor openings), door geometry and split regions — in world metres in the
// map frame of the map they annotate (see grid.h).
//
// Where a label sits (the detector and the evaluation depend on it):
//   - closed_room / open_room: the midpoint of the doorway, i.e. of the two jamb points
//     (the inner faces of the wall ends that bound the opening), on the wall's centreline.
//   - corridor: at each intersection, one label per corridor branch, on the branch's
//     centreline where the branch meets the intersection area (the "mouth": the line
//     joining the two wall corners where the branch's walls end).
// File format (YAML, version 1): documented in docs/labels.md.
#ifndef NAVFEAT_COMMON_MAP_LABELS_H_
#define NAVFEAT_COMMON_MAP_LABELS_H_

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace navfeat::common::map {

enum class FeatureClass { kClosedRoom = 0, kOpenRoom = 1, kCorridor = 2 };
inline constexpr int kNumClasses = 3;
// "closed_room", "open_room", "corridor".
const char* ToString(FeatureClass c);
std::optional<FeatureClass> FeatureClassFromString(const std::string& s);

enum class Side { kLeft, kRight };  // relative to the direction jamb_a -> jamb_b
enum class Jamb { kA, kB };

struct Doorway {
  Eigen::Vector2d jamb_a_m{0, 0};
  Eigen::Vector2d jamb_b_m{0, 0};
  Jamb hinge = Jamb::kA;         // the jamb the panel turns about
  Side swing = Side::kLeft;      // side of a->b the panel opens into
  Side room = Side::kLeft;       // side of a->b the room behind the door lies on
  bool room_mapped = true;       // the room behind the door exists in the map
  bool panel_in_map = false;     // a door panel is drawn in the map image
  double panel_angle_deg = 0.0;  // its opening angle if drawn (0 = closed)
  double width_m() const { return (jamb_b_m - jamb_a_m).norm(); }
  bool operator==(const Doorway&) const = default;
};

struct Feature {
  std::string id;
  FeatureClass cls = FeatureClass::kClosedRoom;
  Eigen::Vector2d position_m{0, 0};
  std::optional<Doorway> door;  // closed_room / open_room
  std::string intersection;     // corridor: id of its intersection
  bool operator==(const Feature&) const = default;
};

enum class Split { kTrain, kVal, kTest };
const char* ToString(Split s);
std::optional<Split> SplitFromString(const std::string& s);

struct SplitRegion {
  Split split = Split::kTrain;
  std::vector<Eigen::Vector2d> polygon_m;  // simple polygon, any orientation
  bool operator==(const SplitRegion&) const = default;
};

struct MapLabels {
  std::string map;                 // the map's YAML, relative to the labels file's folder
  std::optional<Split> whole_map;  // a map used wholly for one split
  std::vector<Feature> features;
  std::vector<SplitRegion> regions;
  // The split of a point: the first region containing it, else whole_map, else none.
  std::optional<Split> SplitAt(const Eigen::Vector2d& p_m) const;
  bool operator==(const MapLabels&) const = default;
};

// Crossing-number test with the half-open rule: of two polygons sharing an edge, a point
// on it lies in exactly one. Any orientation; the polygon need not be closed explicitly.
bool PointInPolygon(const std::vector<Eigen::Vector2d>& polygon_m, const Eigen::Vector2d& p_m);

// Strict reader: every error names the file, the line, the feature (index and id) and the
// key. A door feature without `position` gets the jambs' midpoint.
MapLabels LoadLabels(const std::string& path);
// Writes the format LoadLabels reads (atomically); LoadLabels(SaveLabels(l)) == l.
void SaveLabels(const MapLabels& labels, const std::string& path);
// The text SaveLabels writes (`path` only names the file in errors), for a writer that
// adds its own comments before it.
std::string LabelsText(const MapLabels& labels, const std::string& path);

}  // namespace navfeat::common::map

#endif  // NAVFEAT_COMMON_MAP_LABELS_H_
