#include "infer/eval/report.h"

#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"

namespace navfeat::infer::eval {

std::vector<PrPoint> SweepThresholds(const ScoredMatches& matches, FeatureClass cls, double step) {
  std::vector<PrPoint> out;
  // Integer steps: no accumulated rounding, 1.0 itself included.
  const int n = static_cast<int>(std::lround(1.0 / step));
  for (int k = 0; k <= n; ++k) {
    const double t = k * step;
    out.push_back({t, matches.At(cls, t)});
  }
  return out;
}

double BestF1Threshold(const std::vector<PrPoint>& curve, double lo, double hi, double fallback) {
  double best_t = fallback, best_f1 = 0.0;
  for (const PrPoint& p : curve) {
    if (p.threshold < lo - 1e-9 || p.threshold > hi + 1e-9 || p.counts.tp == 0) continue;
    const double f1 = p.counts.f1();
    if (f1 > best_f1 || (f1 == best_f1 && p.threshold > best_t)) {
      best_f1 = f1;
      best_t = p.threshold;
    }
  }
  return best_t;
}

namespace {
nlohmann::json Number(double v) { return std::isnan(v) ? nlohmann::json() : nlohmann::json(v); }
}  // namespace

nlohmann::json CountsJson(const Counts& c) {
  return {{"tp", c.tp},
          {"fp", c.fp},
          {"fn", c.fn},
          {"precision", Number(c.precision())},
          {"recall", Number(c.recall())},
          {"f1", Number(c.f1())}};
}

std::string FormatMetric(double v, int digits) {
  if (std::isnan(v)) return "–";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

std::string MetricsTable(const ClassCounts& counts) {
  std::ostringstream s;
  s << "| class | labels | TP | FP | FN | precision | recall | F1 |\n"
    << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  for (int k = 0; k < kNumClasses; ++k) {
    const Counts& c = counts[k];
    s << "| " << common::map::ToString(static_cast<FeatureClass>(k)) << " | " << c.tp + c.fn
      << " | " << c.tp << " | " << c.fp << " | " << c.fn << " | " << FormatMetric(c.precision())
      << " | " << FormatMetric(c.recall()) << " | " << FormatMetric(c.f1()) << " |\n";
  }
  return s.str();
}

std::string AllVsObservableTable(const ClassCounts& all, const ClassCounts& observable,
                                 const std::array<int64_t, kNumClasses>& unobservable,
                                 const std::array<int64_t, kNumClasses>& ignored) {
  std::ostringstream s;
  s << "| class | all: labels | P | R | F1 | observable: labels | P | R | F1 | unobservable "
       "labels | ignored detections |\n"
    << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (int k = 0; k < kNumClasses; ++k) {
    s << "| " << common::map::ToString(static_cast<FeatureClass>(k));
    for (const Counts& c : {all[k], observable[k]}) {
      s << " | " << c.tp + c.fn << " | " << FormatMetric(c.precision()) << " | "
        << FormatMetric(c.recall()) << " | " << FormatMetric(c.f1());
    }
    s << " | " << unobservable[k] << " | " << ignored[k] << " |\n";
  }
  return s.str();
}

void WritePrCurvePng(const std::string& path, const std::vector<PrPoint>& curve, double threshold,
                     const std::string& title) {
  constexpr int kSize = 520, kLeft = 60, kTop = 40, kPlot = 420;
  cv::Mat img(kSize, kSize, CV_8UC3, cv::Scalar(255, 255, 255));
  auto to_px = [&](double recall, double precision) {
    return cv::Point(kLeft + static_cast<int>(std::lround(recall * kPlot)),
                     kTop + kPlot - static_cast<int>(std::lround(precision * kPlot)));
  };
  const cv::Scalar grey(200, 200, 200), black(0, 0, 0), blue(180, 80, 20), red(40, 40, 220);
  for (int k = 0; k <= 10; ++k) {
    const double f = k / 10.0;
    cv::line(img, to_px(f, 0), to_px(f, 1), grey, 1);
    cv::line(img, to_px(0, f), to_px(1, f), grey, 1);
    char buf[8];
    std::snprintf(buf, sizeof(buf), "%.1f", f);
    cv::putText(img, buf, to_px(f, 0) + cv::Point(-12, 18), cv::FONT_HERSHEY_SIMPLEX, 0.4, black);
    cv::putText(img, buf, to_px(0, f) + cv::Point(-36, 5), cv::FONT_HERSHEY_SIMPLEX, 0.4, black);
  }
  cv::rectangle(img, to_px(0, 1), to_px(1, 0), black, 1);
  cv::putText(img, "recall", cv::Point(kLeft + kPlot / 2 - 25, kSize - 12),
              cv::FONT_HERSHEY_SIMPLEX, 0.5, black);
  cv::putText(img, "precision", cv::Point(4, kTop - 10), cv::FONT_HERSHEY_SIMPLEX, 0.5, black);
  cv::putText(img, title, cv::Point(kLeft + 70, kTop - 14), cv::FONT_HERSHEY_SIMPLEX, 0.5, black);
  // Only thresholds with detections have a precision; the curve joins those.
  std::vector<cv::Point> pts;
  const PrPoint* op = nullptr;
  for (const PrPoint& p : curve) {
    if (std::isnan(p.counts.precision()) || std::isnan(p.counts.recall())) continue;
    pts.push_back(to_px(p.counts.recall(), p.counts.precision()));
    if (op == nullptr || std::abs(p.threshold - threshold) < std::abs(op->threshold - threshold)) {
      op = &p;
    }
  }
  if (pts.size() >= 2) cv::polylines(img, pts, false, blue, 2, cv::LINE_AA);
  for (const cv::Point& p : pts) cv::circle(img, p, 2, blue, cv::FILLED);
  if (op != nullptr) {
    const cv::Point p = to_px(op->counts.recall(), op->counts.precision());
    cv::circle(img, p, 6, red, 2);
    char buf[96];
    std::snprintf(buf, sizeof(buf), "t=%.2f  P=%.2f R=%.2f", op->threshold, op->counts.precision(),
                  op->counts.recall());
    cv::putText(img, buf, cv::Point(kLeft + 8, kTop + kPlot - 10), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                red);
  } else {
    cv::putText(img, "no detections", cv::Point(kLeft + 140, kTop + kPlot / 2),
                cv::FONT_HERSHEY_SIMPLEX, 0.6, red);
  }
  std::vector<uchar> png;
  if (!cv::imencode(".png", img, png)) {
    throw common::FileError(path, "", "cannot encode the PNG");
  }
  common::WriteFileAtomically(
      path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

MeanStd Aggregate(const std::vector<double>& values) {
  MeanStd m;
  double sum = 0.0;
  for (double v : values) {
    if (std::isnan(v)) continue;
    sum += v;
    ++m.n;
  }
  if (m.n == 0) return {std::nan(""), std::nan(""), 0};
  m.mean = sum / m.n;
  double ss = 0.0;
  for (double v : values) {
    if (!std::isnan(v)) ss += (v - m.mean) * (v - m.mean);
  }
  m.std = m.n > 1 ? std::sqrt(ss / (m.n - 1)) : 0.0;
  return m;
}

std::string FormatMeanStd(const MeanStd& m, int digits) {
  if (m.n == 0) return "–";
  return FormatMetric(m.mean, digits) + " ± " + FormatMetric(m.std, digits);
}

std::array<ClassSummary, kNumClasses> SummariseRuns(const std::vector<ClassCounts>& runs) {
  std::array<ClassSummary, kNumClasses> out;
  for (int k = 0; k < kNumClasses; ++k) {
    std::vector<double> p, r, f;
    for (const ClassCounts& run : runs) {
      p.push_back(run[k].precision());
      r.push_back(run[k].recall());
      f.push_back(run[k].f1());
      out[k].total += run[k];
    }
    out[k].precision = Aggregate(p);
    out[k].recall = Aggregate(r);
    out[k].f1 = Aggregate(f);
  }
  return out;
}

nlohmann::json SummaryJson(const std::array<ClassSummary, kNumClasses>& s) {
  nlohmann::json j = nlohmann::json::object();
  auto ms = [](const MeanStd& m) {
    return nlohmann::json{{"mean", Number(m.mean)}, {"std", Number(m.std)}, {"runs", m.n}};
  };
  for (int k = 0; k < kNumClasses; ++k) {
    j[common::map::ToString(static_cast<FeatureClass>(k))] = {{"precision", ms(s[k].precision)},
                                                              {"recall", ms(s[k].recall)},
                                                              {"f1", ms(s[k].f1)},
                                                              {"total", CountsJson(s[k].total)}};
  }
  return j;
}

std::string SummaryTable(const std::array<ClassSummary, kNumClasses>& s) {
  std::ostringstream o;
  o << "| class | precision | recall | F1 | TP | FP | FN |\n"
    << "|---|---:|---:|---:|---:|---:|---:|\n";
  for (int k = 0; k < kNumClasses; ++k) {
    o << "| " << common::map::ToString(static_cast<FeatureClass>(k)) << " | "
      << FormatMeanStd(s[k].precision) << " | " << FormatMeanStd(s[k].recall) << " | "
      << FormatMeanStd(s[k].f1) << " | " << s[k].total.tp << " | " << s[k].total.fp << " | "
      << s[k].total.fn << " |\n";
  }
  return o.str();
}

}  // namespace navfeat::infer::eval
