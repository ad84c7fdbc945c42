// Rendering a map and its labels to an image (`navfeat map render`).
//
// Map cells: free white, occupied black, unknown grey, scale-mode probabilities as grey
// levels. Labels: closed_room green filled circle, open_room blue filled diamond, corridor
// purple filled square; a door's jambs joined by a line in its class colour; split
// regions outlined (train orange, val teal, test red) and tagged. A footer strip below the
// map holds the legend and a scale bar, so they never hide map content.
// Image convention: grid row iy is drawn at image row (top - iy) (north up, as the map's
// own image); world points go through OccupancyGrid::WorldToGrid (grid.h).
#ifndef NAVFEAT_COMMON_MAP_RENDER_H_
#define NAVFEAT_COMMON_MAP_RENDER_H_

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

#include "common/map/grid.h"
#include "common/map/labels.h"

namespace navfeat::common::map {

struct RenderOptions {
  int scale = 1;             // output pixels per map cell (1..32)
  bool show_ids = false;     // write each feature's id beside its marker
  double grid_step_m = 0.0;  // > 0: thin world-coordinate grid lines every this many m
  // World-frame box (min x, min y, max x, max y) to show; nullopt: the whole map.
  std::optional<Eigen::Vector4d> crop_m;
};

// Footer height in pixels below the map area.
inline constexpr int kFooterPx = 40;
// Minimum canvas width so the legend fits; narrower maps are padded on the right.
inline constexpr int kMinCanvasWidthPx = 720;

// BGR colours, exposed for tests and for other tools' overlays.
inline const cv::Scalar kClosedRoomColor(0, 160, 0);
inline const cv::Scalar kOpenRoomColor(220, 90, 0);
inline const cv::Scalar kCorridorColor(170, 0, 150);

// Renders `grid` with optional `labels` (nullptr: the map only). Throws common::Error on
// a bad scale or an empty crop.
cv::Mat RenderMap(const OccupancyGrid& grid, const MapLabels* labels, const RenderOptions& opt);

// Writes an image as PNG atomically (common::WriteFileAtomically).
void WritePng(const cv::Mat& image, const std::string& path);

}  // namespace navfeat::common::map

#endif  // NAVFEAT_COMMON_MAP_RENDER_H_
