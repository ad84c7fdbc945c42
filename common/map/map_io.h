// Reading and writing maps in the ROS map_server format, exactly: a YAML file with
// image, resolution, origin, negate, occupied_thresh, free_thresh and mode, beside a
// PGM / PNG image. Conversion (map_server's): p = mean of the channels / 255;
// occ = negate ? p : 1 - p; trinary: occ > occupied_thresh -> 100, occ < free_thresh
// -> 0, else -1; scale: likewise, but in-between values become 0..100 (99 at most);
// raw: the pixel value itself. See grid.h for the coordinate convention.
#ifndef NAVFEAT_COMMON_MAP_MAP_IO_H_
#define NAVFEAT_COMMON_MAP_MAP_IO_H_

#include <string>

#include "common/map/grid.h"

namespace navfeat::common::map {

// Largest image accepted, in pixels per side (a 20,000 px side at 5 cm is 1 km).
inline constexpr int kMaxImageSidePx = 20000;

// Loads YAML + image. Every failure throws common::Error naming the file and the key.
OccupancyGrid LoadMap(const std::string& yaml_path);

// Writes `<stem>.yaml` and `<stem>.pgm` (trinary: 0 occupied, 254 free, 205 unknown, as
// map_saver does; scale maps keep their probabilities), both atomically, image first.
// A scale map with unknown cells becomes `<stem>.png` (RGBA) instead, because map_server
// reads unknown in scale mode only from transparent pixels. Throws if a cell value cannot
// be expressed with the grid's mode and thresholds (e.g. 50 in a trinary map).
void SaveMap(const OccupancyGrid& grid, const std::string& yaml_path);

}  // namespace navfeat::common::map

#endif  // NAVFEAT_COMMON_MAP_MAP_IO_H_
