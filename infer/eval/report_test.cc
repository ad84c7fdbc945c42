#include "infer/eval/report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "infer/eval/test_points.h"

namespace navfeat::infer::eval {
namespace {

ScoredMatches SomeMatches() { return test_points::OpenRoomCurve(); }

// F1 of SomeMatches: 0.6 up to 0.2, 2/3 over (0.2, 0.3], 0.5 to 0.5, 4/7 to 0.7, 1/3 to
// 0.9, no true positive above.
TEST(SweepTest, BestF1ThresholdTakesTheHighestOfTheBest) {
  const std::vector<PrPoint> curve = SweepThresholds(SomeMatches(), FeatureClass::kOpenRoom, 0.05);
  EXPECT_NEAR(BestF1Threshold(curve), 0.30, 1e-12);             // 0.25 and 0.30 tie at 2/3
  EXPECT_NEAR(BestF1Threshold(curve, 0.35, 0.6), 0.60, 1e-12);  // 0.55 and 0.60 at 4/7
  EXPECT_EQ(BestF1Threshold(curve, 0.92, 0.95, 0.5), 0.5);      // no true positive there
}

TEST(SweepTest, RecallNeverRisesWithTheThreshold) {
  const std::vector<PrPoint> curve = SweepThresholds(SomeMatches(), FeatureClass::kOpenRoom, 0.05);
  ASSERT_EQ(curve.size(), 21u);
  EXPECT_DOUBLE_EQ(curve.front().threshold, 0.0);
  EXPECT_DOUBLE_EQ(curve.back().threshold, 1.0);
  for (size_t k = 1; k < curve.size(); ++k) {
    EXPECT_LE(curve[k].counts.recall(), curve[k - 1].counts.recall()) << k;
    EXPECT_LE(curve[k].counts.tp + curve[k].counts.fp,
              curve[k - 1].counts.tp + curve[k - 1].counts.fp);
  }
  EXPECT_EQ(curve[0].counts, (Counts{3, 3, 1}));
  EXPECT_EQ(curve[10].counts, (Counts{2, 2, 2}));  // t = 0.5
  EXPECT_EQ(curve[20].counts, (Counts{0, 0, 4}));
}

TEST(AggregateTest, MeanAndSampleStdIgnoringUndefined) {
  const MeanStd m = Aggregate({1.0, 2.0, 3.0, std::nan("")});
  EXPECT_EQ(m.n, 3);
  EXPECT_DOUBLE_EQ(m.mean, 2.0);
  EXPECT_DOUBLE_EQ(m.std, 1.0);
  EXPECT_EQ(Aggregate({0.5}).std, 0.0);
  EXPECT_EQ(Aggregate({}).n, 0);
  EXPECT_EQ(FormatMeanStd(m), "2.00 ± 1.00");
  EXPECT_EQ(FormatMeanStd(Aggregate({})), "–");
}

TEST(SummariseRunsTest, PerRunMetricsThenMean) {
  ClassCounts a{}, b{};
  a[0] = {1, 1, 0};  // P 0.5, R 1
  b[0] = {3, 0, 1};  // P 1, R 0.75
  b[2] = {0, 2, 0};  // corridor only in run b: P 0, R undefined
  const auto s = SummariseRuns({a, b});
  EXPECT_DOUBLE_EQ(s[0].precision.mean, 0.75);
  EXPECT_DOUBLE_EQ(s[0].recall.mean, 0.875);
  EXPECT_EQ(s[0].total, (Counts{4, 1, 1}));
  EXPECT_EQ(s[2].recall.n, 0);
  EXPECT_EQ(s[2].precision.n, 1);
  EXPECT_EQ(s[1].precision.n, 0);
  const nlohmann::json j = SummaryJson(s);
  EXPECT_TRUE(j["corridor"]["recall"]["mean"].is_null());
  EXPECT_EQ(j["closed_room"]["total"]["tp"], 4);
  EXPECT_NE(SummaryTable(s).find("| closed_room | 0.75 ± 0.35 | 0.88 ± 0.18 |"), std::string::npos)
      << SummaryTable(s);
}

TEST(ReportTest, TableAndJson) {
  ClassCounts c{};
  c[0] = {3, 1, 2};
  const std::string t = MetricsTable(c);
  EXPECT_NE(t.find("| closed_room | 5 | 3 | 1 | 2 | 0.75 | 0.60 | 0.67 |"), std::string::npos) << t;
  EXPECT_NE(t.find("| open_room | 0 | 0 | 0 | 0 | – | – | – |"), std::string::npos) << t;
  const nlohmann::json j = CountsJson(c[1]);
  EXPECT_TRUE(j["precision"].is_null());
  EXPECT_EQ(CountsJson(c[0])["recall"], 0.6);
}

TEST(ReportTest, PrCurvePng) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("navfeat_pr_" + std::to_string(::getpid()) + ".png"))
                               .string();
  WritePrCurvePng(path, SweepThresholds(SomeMatches(), FeatureClass::kOpenRoom), 0.5, "open_room");
  const cv::Mat img = cv::imread(path);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 520);
  EXPECT_EQ(img.rows, 520);
  std::filesystem::remove(path);
  EXPECT_THROW(WritePrCurvePng("/proc/no/such/dir/x.png", {}, 0.5, "x"), std::exception);
}

TEST(AllVsObservableTableTest, BothScoresAndTheUnobservableCounts) {
  const ClassCounts all = {Counts{2, 2, 2}, Counts{0, 1, 1}, Counts{0, 0, 0}};
  const ClassCounts observable = {Counts{2, 1, 0}, Counts{0, 1, 0}, Counts{0, 0, 0}};
  const std::string t = AllVsObservableTable(all, observable, {2, 1, 0}, {1, 0, 0});
  EXPECT_NE(t.find("| closed_room | 4 | 0.50 | 0.50 | 0.50 | 2 | 0.67 | 1.00 | 0.80 | 2 | 1 |"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("| open_room | 1 | 0.00 | 0.00 | 0.00 | 0 | 0.00 | – | 0.00 | 1 | 0 |"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("| corridor | 0 | – | – | – | 0 | – | – | – | 0 | 0 |"), std::string::npos) << t;
}

}  // namespace
}  // namespace navfeat::infer::eval
