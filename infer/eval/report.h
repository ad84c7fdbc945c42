// Writing evaluation results: per-class precision / recall / F1 as JSON and as a markdown
// table, precision-recall curves (threshold sweep) as data and as PNGs, and the mean ± std
// of metrics over repeated runs (Experiment Two's 30 seeds).
//
// Conventions: classes in FeatureClass order (closed_room, open_room, corridor); a metric
// that is undefined (no detections: precision; no labels: recall) is JSON null and "–" in
// tables, and is left out of means (the count of runs that had it is stored). Standard
// deviations are sample deviations (n - 1), 0 for a single run. The PR curve plots recall
// on x, precision on y, one point per threshold (thresholds descending from the left of the
// curve); its operating point (the reported threshold) is marked.
#ifndef NAVFEAT_INFER_EVAL_REPORT_H_
#define NAVFEAT_INFER_EVAL_REPORT_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "infer/match.h"

namespace navfeat::infer::eval {

struct PrPoint {
  double threshold = 0.0;
  Counts counts;
};

// Counts at thresholds 0, step, 2 step, ... up to 1 (inclusive within rounding).
std::vector<PrPoint> SweepThresholds(const ScoredMatches& matches, FeatureClass cls,
                                     double step = 0.01);

// The threshold of the curve's best F1 among its points in [lo, hi] (ties: the higher
// threshold, i.e. fewer detections); `fallback` when none there has a true positive.
double BestF1Threshold(const std::vector<PrPoint>& curve, double lo = 0.05, double hi = 0.95,
                       double fallback = 0.5);

// {"tp", "fp", "fn", "precision", "recall", "f1"} (null for undefined metrics).
nlohmann::json CountsJson(const Counts& c);

// The markdown table of one result: a row per class.
std::string MetricsTable(const ClassCounts& counts);

// Two scores of the same detections side by side (Experiment One): every label in view and
// the observable labels only (frames.h), with the unobservable labels per class and the
// detections the observable score ignores.
std::string AllVsObservableTable(const ClassCounts& all, const ClassCounts& observable,
                                 const std::array<int64_t, kNumClasses>& unobservable,
                                 const std::array<int64_t, kNumClasses>& ignored);

// A 520 x 520 PNG of one class's curve, the operating point `threshold` marked. Throws
// common::Error naming the file if it cannot be written.
void WritePrCurvePng(const std::string& path, const std::vector<PrPoint>& curve, double threshold,
                     const std::string& title);

// Mean and sample standard deviation of the defined values (NaN ignored).
struct MeanStd {
  double mean = 0.0, std = 0.0;
  int n = 0;  // defined values
};
MeanStd Aggregate(const std::vector<double>& values);
// "0.81 ± 0.04" ("–" if n == 0); digits after the point.
std::string FormatMeanStd(const MeanStd& m, int digits = 2);
// "0.81" or "–" for NaN.
std::string FormatMetric(double v, int digits = 2);

// Per-class precision / recall / F1 over runs (each entry: one run's counts).
struct ClassSummary {
  MeanStd precision, recall, f1;
  Counts total;  // counts summed over the runs
};
std::array<ClassSummary, kNumClasses> SummariseRuns(const std::vector<ClassCounts>& runs);
nlohmann::json SummaryJson(const std::array<ClassSummary, kNumClasses>& s);
// Markdown: class | precision | recall | F1 (mean ± std) | TP FP FN summed.
std::string SummaryTable(const std::array<ClassSummary, kNumClasses>& s);

}  // namespace navfeat::infer::eval

#endif  // NAVFEAT_INFER_EVAL_REPORT_H_
