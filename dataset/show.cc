#include "dataset/show.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "common/atomic_file.h"
#include "common/error.h"
#include "dataset/observability.h"

namespace navfeat::dataset {
namespace {

constexpr int kPanelPx = 488;
constexpr int kCaptionPx = 28;

cv::Scalar ClassColour(FeatureClass c) {  // BGR
  switch (c) {
    case FeatureClass::kClosedRoom:
      return {40, 170, 40};
    case FeatureClass::kOpenRoom:
      return {220, 90, 20};
    case FeatureClass::kCorridor:
      return {170, 40, 160};
  }
  return {0, 0, 0};
}

cv::Mat ToPanel(const std::vector<float>& v, int n) { return InputImage(v.data(), n, kPanelPx); }

// Robot-frame point -> panel pixel for a panel showing extent_m x extent_m.
cv::Point2d ToPanelPx(const Eigen::Vector2d& p, double extent_m) {
  const Eigen::Vector2d uv = RobotToImage(p, kPanelPx, kPanelPx, extent_m / kPanelPx);
  return {uv.x(), uv.y()};
}

void DrawLabels(cv::Mat& panel, const std::vector<FrameFeature>& features, double extent_m) {
  for (const FrameFeature& f : features) {
    const cv::Point2d p = ToPanelPx(f.position_m, extent_m);
    if (f.door) {
      cv::line(panel, ToPanelPx(f.door->jamb_a_m, extent_m), ToPanelPx(f.door->jamb_b_m, extent_m),
               ClassColour(f.cls), 2, cv::LINE_AA);
    }
    cv::circle(panel, p, 7, ClassColour(f.cls), 2, cv::LINE_AA);
  }
}

// A black cross over each label of the crop that is not observable in `image`
// (observability.h): the training targets leave those out with --targets observable.
void MarkUnobservable(cv::Mat& panel, const std::vector<FrameFeature>& features,
                      const std::vector<float>& image, const InputOptions& input) {
  for (const FrameFeature& f : features) {
    const Eigen::Vector2d& q = f.position_m;
    if (std::abs(q.x()) >= input.crop_m / 2 || std::abs(q.y()) >= input.crop_m / 2) continue;
    if (ObservableIn(image.data(), input.size_px, input.resolution_m(), q)) continue;
    const cv::Point2d p = ToPanelPx(q, input.crop_m);
    cv::line(panel, p + cv::Point2d(-6, -6), p + cv::Point2d(6, 6), {0, 0, 0}, 2, cv::LINE_AA);
    cv::line(panel, p + cv::Point2d(-6, 6), p + cv::Point2d(6, -6), {0, 0, 0}, 2, cv::LINE_AA);
  }
}

void DrawRobot(cv::Mat& panel, const Similarity& t, double extent_m) {
  const cv::Point2d o = ToPanelPx(t.Apply({0, 0}), extent_m);
  const cv::Point2d f = ToPanelPx(t.Apply({0.5, 0}), extent_m);
  cv::arrowedLine(panel, o, f, {0, 0, 230}, 2, cv::LINE_AA, 0, 0.35);
}

void DrawGrid(cv::Mat& panel, int cells) {
  for (int k = 1; k < cells; ++k) {
    const int x = k * kPanelPx / cells;
    cv::line(panel, {x, 0}, {x, kPanelPx}, {0, 200, 230}, 1);
    cv::line(panel, {0, x}, {kPanelPx, x}, {0, 200, 230}, 1);
  }
}

}  // namespace

cv::Mat InputImage(const float* values, int n, int out_px) {
  cv::Mat grey(n, n, CV_8UC1);
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      grey.at<uint8_t>(r, c) = cv::saturate_cast<uint8_t>(255.0f * (1.0f - values[r * n + c]));
    }
  }
  cv::Mat big, bgr;
  cv::resize(grey, big, cv::Size(out_px, out_px), 0, 0, cv::INTER_NEAREST);
  cv::cvtColor(big, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

cv::Mat RenderFrame(const Frame& frame, const Similarity& t, const InputOptions& input,
                    const GridOptions& grid, const std::string& caption) {
  const Sample s = MakeSample(frame, t, input);
  cv::Mat laser = ToPanel(s.laser, input.size_px), gmap = ToPanel(s.gmap, input.size_px);
  for (cv::Mat* p : {&laser, &gmap}) {
    DrawGrid(*p, grid.cells);
    DrawLabels(*p, s.features, input.crop_m);
    MarkUnobservable(*p, s.features, p == &laser ? s.laser : s.gmap, input);
    DrawRobot(*p, t, input.crop_m);
  }
  // The whole local map, unaugmented, with the crop's (moved) outline.
  std::vector<float> local(static_cast<size_t>(frame.gmap.height_px) * frame.gmap.width_px);
  for (size_t k = 0; k < local.size(); ++k) local[k] = EncodeOccupancy(frame.gmap.cells[k]);
  const double extent_m = frame.gmap.height_px * frame.gmap.resolution_m;
  cv::Mat whole = frame.gmap.height_px == frame.gmap.width_px && !local.empty()
                      ? ToPanel(local, frame.gmap.height_px)
                      : cv::Mat(kPanelPx, kPanelPx, CV_8UC3, cv::Scalar(128, 128, 128));
  const double h = input.crop_m / 2;
  const Eigen::Vector2d corners[4] = {{h, h}, {h, -h}, {-h, -h}, {-h, h}};
  for (int k = 0; k < 4; ++k) {
    cv::line(whole, ToPanelPx(t.Invert(corners[k]), extent_m),
             ToPanelPx(t.Invert(corners[(k + 1) % 4]), extent_m), {0, 200, 230}, 2, cv::LINE_AA);
  }
  DrawLabels(whole, frame.features, extent_m);
  DrawRobot(whole, Similarity{}, extent_m);
  // The target grid.
  cv::Mat targets(kPanelPx, kPanelPx, CV_8UC3, cv::Scalar(255, 255, 255));
  std::vector<float> tv(grid.size());
  EncodeTargets(s.features, grid, tv.data());
  const double cell_px = static_cast<double>(kPanelPx) / grid.cells;
  for (int i = 0; i < grid.cells; ++i) {
    for (int j = 0; j < grid.cells; ++j) {
      const float* v = &tv[(static_cast<size_t>(i) * grid.cells + j) * kTargetChannels];
      const cv::Point tl(static_cast<int>(j * cell_px), static_cast<int>(i * cell_px));
      const cv::Point br(static_cast<int>((j + 1) * cell_px), static_cast<int>((i + 1) * cell_px));
      if (v[0] > 0) {
        const int cls = v[3] > 0 ? 0 : v[4] > 0 ? 1 : 2;
        cv::Scalar c = ClassColour(static_cast<FeatureClass>(cls));
        cv::rectangle(targets, tl, br, c * 0.35 + cv::Scalar(165, 165, 165), cv::FILLED);
        const cv::Point2d dot(tl.x + v[1] * cell_px, tl.y + v[2] * cell_px);
        cv::circle(targets, dot, 6, c, cv::FILLED, cv::LINE_AA);
        cv::putText(targets, common::map::ToString(static_cast<FeatureClass>(cls)),
                    {tl.x + 4, br.y - 6}, cv::FONT_HERSHEY_SIMPLEX, 0.4, {0, 0, 0}, 1, cv::LINE_AA);
      }
      cv::rectangle(targets, tl, br, {90, 90, 90}, 1);
    }
  }
  cv::Mat out(kPanelPx + kCaptionPx, 4 * kPanelPx + 3 * 6, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Mat* panels[4] = {&laser, &gmap, &whole, &targets};
  const char* titles[4] = {"laser input", "GMap input", "GMap local map", "targets"};
  for (int k = 0; k < 4; ++k) {
    panels[k]->copyTo(out(cv::Rect(k * (kPanelPx + 6), kCaptionPx, kPanelPx, kPanelPx)));
    cv::putText(out, titles[k], {k * (kPanelPx + 6) + 4, kCaptionPx + 18}, cv::FONT_HERSHEY_SIMPLEX,
                0.55, {0, 0, 230}, 1, cv::LINE_AA);
  }
  cv::putText(out, caption, {4, 19}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {0, 0, 0}, 1, cv::LINE_AA);
  return out;
}

void WriteFramePng(const std::string& path, const cv::Mat& image) {
  std::vector<uint8_t> png;
  if (!cv::imencode(".png", image, png)) {
    throw common::FileError(path, "", "PNG encoding failed");
  }
  common::WriteFileAtomically(
      path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace navfeat::dataset
