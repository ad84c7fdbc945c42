#include "sim/run/render.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "common/error.h"
#include "sim/plan/waypoints.h"
#include "sim/run/recorder.h"
#include "sim/run/test_building.h"

namespace navfeat::sim::run {
namespace {

namespace fs = std::filesystem;

TEST(RenderRunTest, DrawsTrajectoriesScansAndTheMap) {
  const fs::path dir =
      fs::temp_directory_path() / ("navfeat_render_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  RunOptions o;
  o.map_path = WriteTestBuilding(dir / "maps");
  o.labels_path = (dir / "maps" / "labels.yaml").string();
  o.trajectory = (dir / "w.yaml").string();
  plan::Waypoints w;
  w.points_m = {{2.0, 2.0}, {8.0, 2.0}};
  plan::SaveWaypoints(w, o.trajectory);
  RecordRun(o, (dir / "run").string());
  RenderRunOptions opt;
  opt.pixels_per_m = 20.0;
  opt.margin_m = 2.0;
  const cv::Mat img = RenderRun((dir / "run").string(), opt);
  // View: the path's box x in [2, 8] m, y = 2 m, plus 2 m: 200 x 80 px under a 28 px
  // legend, padded to 640 px wide.
  EXPECT_EQ(img.cols, 640);
  EXPECT_NEAR(img.rows, 28 + 80, 2);
  int green = 0, red = 0, black = 0;
  for (int r = 28; r < img.rows; ++r) {
    for (int c = 0; c < img.cols; ++c) {
      const cv::Vec3b p = img.at<cv::Vec3b>(r, c);
      green += p[1] > 150 && p[0] < 60 && p[2] < 60;
      red += p[2] > 200 && p[0] < 80 && p[1] < 80;
      black += p[0] == 0 && p[1] == 0 && p[2] == 0;
    }
  }
  EXPECT_GT(green, 100);   // the true trajectory, ~6 m at 20 px/m
  EXPECT_GT(red, 50);      // scan hits on the corridor walls
  EXPECT_GT(black, 1000);  // walls
  EXPECT_THROW(RenderRun((dir / "missing").string()), common::Error);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace navfeat::sim::run
