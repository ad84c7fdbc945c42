#include "train/curves.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "common/error.h"

namespace navfeat::train {
namespace {

std::vector<EpochRecord> TwoEpochs() {
  EpochRecord a;
  a.epoch = 1;
  a.steps = 10;
  a.train = {1.5, 1.0, 0.25, 0.125};
  a.val = {1.25, 0.75, 0.5, 0.0625};
  a.samples_per_s = 12.5;
  a.epoch_s = 3.0;
  a.wall_s = 3.0;
  EpochRecord b = a;
  b.epoch = 2;
  b.steps = 20;
  b.train = {0.75, 0.5, 0.125, 0.0625};
  b.val = {1.0 / 3.0, 0.25, 0.125, 0.03125};
  b.wall_s = 6.0;
  return {a, b};
}

TEST(LogCsv, ExactText) {
  EXPECT_EQ(FormatLogCsv(TwoEpochs()),
            "epoch,steps,train_total,train_ce,train_xy,train_conf,val_total,val_ce,val_xy,"
            "val_conf,samples_per_s,epoch_s,wall_s\n"
            "1,10,1.5,1,0.25,0.125,1.25,0.75,0.5,0.0625,12.50,3.00,3.00\n"
            "2,20,0.75,0.5,0.125,0.0625,0.333333,0.25,0.125,0.03125,12.50,3.00,6.00\n");
}

TEST(LogCsv, ParsesWhatItWritesAndNamesBadLines) {
  const std::string text = FormatLogCsv(TwoEpochs());
  const std::vector<EpochRecord> log = ParseLogCsv(text, "log.csv");
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log[1].epoch, 2);
  EXPECT_EQ(log[1].steps, 20);
  EXPECT_EQ(log[1].val.total, 0.333333);
  EXPECT_EQ(log[0].train.conf, 0.125);
  EXPECT_EQ(FormatLogCsv(log), text);  // printing the parsed values gives the same bytes
  try {
    ParseLogCsv(text + "3,30,1\n", "log.csv");
    FAIL();
  } catch (const common::Error& e) {
    EXPECT_STREQ(e.what(), "log.csv: line 4: 3 fields, expected 13");
  }
  try {
    ParseLogCsv("epoch,steps\n", "x.csv");
    FAIL();
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("x.csv: line 1: expected the header epoch,steps,"),
              std::string::npos);
  }
  EXPECT_THROW(ParseLogCsv(text + "3,x,1,1,1,1,1,1,1,1,1,1,1\n", "log.csv"), common::Error);
}

TEST(LogCsv, BestEpochIsTheLowestValidationTotalEarliestOnTies) {
  std::vector<EpochRecord> log = TwoEpochs();
  EXPECT_EQ(BestEpoch(log), 2);
  log.push_back(log[1]);
  log.back().epoch = 3;
  EXPECT_EQ(BestEpoch(log), 2);
  log[0].val.total = 0.1;
  EXPECT_EQ(BestEpoch(log), 1);
  EXPECT_EQ(BestEpoch({}), 0);
}

TEST(Curves, PlotHasTrainAndValidationColours) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("navfeat_curves_test_" + std::to_string(::getpid()) + ".png"))
                               .string();
  PlotCurves(path, TwoEpochs(), "test", 600, 400);
  const cv::Mat img = cv::imread(path);
  ASSERT_EQ(img.cols, 600);
  ASSERT_EQ(img.rows, 400);
  int blue = 0, red = 0;
  for (int r = 0; r < img.rows; ++r) {
    for (int c = 0; c < img.cols; ++c) {
      const cv::Vec3b p = img.at<cv::Vec3b>(r, c);
      blue += p == cv::Vec3b(200, 90, 20);
      red += p == cv::Vec3b(30, 30, 210);
    }
  }
  // Four panels, each with a line and two dots per series.
  EXPECT_GT(blue, 4 * 20);
  EXPECT_GT(red, 4 * 20);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace navfeat::train
