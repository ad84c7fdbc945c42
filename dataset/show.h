// Renders a frame as the network sees it, for `navfeat dataset show`: four panels side by
// side — the laser input, the GMap input (both the crop_m crop, augmented or not, with the
// 5 x 5 target grid and the moved labels; a black cross marks a label not observable in
// that image, observability.h), the whole GMap local map with the crop's outline
// and every label with its door jambs, and the target grid itself (cells coloured by class,
// a dot at each encoded position). Images follow dataset/frame.h (robot forward = up).
// Colours as the paper's Fig. 1: closed_room green, open_room blue, corridor purple.
#ifndef NAVFEAT_DATASET_SHOW_H_
#define NAVFEAT_DATASET_SHOW_H_

#include <opencv2/core.hpp>
#include <string>

#include "dataset/augment.h"
#include "dataset/targets.h"

namespace navfeat::dataset {

// A network input image (n x n values: 0 free, 0.5 unknown, 1 occupied) as a BGR image of
// out_px x out_px: free white, occupied black, unknown grey, nearest-neighbour scaling.
cv::Mat InputImage(const float* values, int n, int out_px);

// `caption` is printed above the panels.
cv::Mat RenderFrame(const Frame& frame, const Similarity& t, const InputOptions& input,
                    const GridOptions& grid, const std::string& caption);

// Writes the rendering as PNG (atomically).
void WriteFramePng(const std::string& path, const cv::Mat& image);

}  // namespace navfeat::dataset

#endif  // NAVFEAT_DATASET_SHOW_H_
