#include "train/curves.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"

namespace navfeat::train {
namespace {

constexpr const char* kHeader =
    "epoch,steps,train_total,train_ce,train_xy,train_conf,val_total,val_ce,val_xy,val_conf,"
    "samples_per_s,epoch_s,wall_s";
constexpr int kColumns = 13;

std::string Num(double v, const char* fmt) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

const char* kTermNames[4] = {"total", "ce", "xy", "conf"};

double Term(const LossValues& v, int k) {
  return k == 0 ? v.total : k == 1 ? v.ce : k == 2 ? v.xy : v.conf;
}

}  // namespace

std::string FormatLogCsv(const std::vector<EpochRecord>& log) {
  std::string s = std::string(kHeader) + "\n";
  for (const EpochRecord& r : log) {
    s += std::to_string(r.epoch) + "," + std::to_string(r.steps);
    for (const LossValues* v : {&r.train, &r.val})
      for (int k = 0; k < 4; ++k) s += "," + Num(Term(*v, k), "%.6g");
    s += "," + Num(r.samples_per_s, "%.2f") + "," + Num(r.epoch_s, "%.2f") + "," +
         Num(r.wall_s, "%.2f") + "\n";
  }
  return s;
}

std::vector<EpochRecord> ParseLogCsv(const std::string& text, const std::string& file) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kHeader)
    throw common::FileError(file, "line 1", std::string("expected the header ") + kHeader);
  std::vector<EpochRecord> log;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    std::vector<double> v;
    std::istringstream fields(line);
    std::string f;
    while (std::getline(fields, f, ',')) {
      char* end = nullptr;
      const double d = std::strtod(f.c_str(), &end);
      if (f.empty() || *end != '\0') {
        throw common::FileError(file, "line " + std::to_string(n), "\"" + f + "\" is not a number");
      }
      v.push_back(d);
    }
    if (static_cast<int>(v.size()) != kColumns) {
      throw common::FileError(
          file, "line " + std::to_string(n),
          std::to_string(v.size()) + " fields, expected " + std::to_string(kColumns));
    }
    EpochRecord r;
    r.epoch = static_cast<int>(v[0]);
    r.steps = static_cast<int64_t>(v[1]);
    r.train = {v[2], v[3], v[4], v[5]};
    r.val = {v[6], v[7], v[8], v[9]};
    r.samples_per_s = v[10];
    r.epoch_s = v[11];
    r.wall_s = v[12];
    log.push_back(r);
  }
  return log;
}

int BestEpoch(const std::vector<EpochRecord>& log) {
  int best = 0;
  double best_v = 0.0;
  for (const EpochRecord& r : log) {
    if (best == 0 || r.val.total < best_v) {
      best = r.epoch;
      best_v = r.val.total;
    }
  }
  return best;
}

void PlotCurves(const std::string& path, const std::vector<EpochRecord>& log,
                const std::string& title, int width_px, int height_px) {
  cv::Mat img(height_px, width_px, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Scalar kTrain(200, 90, 20), kVal(30, 30, 210), kAxis(60, 60, 60), kGrid(225, 225, 225),
      kBest(60, 170, 60);
  const int top = 40;
  const int best = BestEpoch(log);
  std::string heading = title;
  for (const EpochRecord& r : log) {
    if (r.epoch == best)
      heading +=
          "   best: epoch " + std::to_string(best) + ", val total " + Num(r.val.total, "%.4g");
  }
  // A long architecture string must not run off the right edge: shrink the heading to fit.
  int baseline = 0;
  const int heading_px =
      cv::getTextSize(heading, cv::FONT_HERSHEY_SIMPLEX, 0.55, 1, &baseline).width;
  const double heading_scale = std::min(0.55, 0.55 * (width_px - 24) / std::max(1, heading_px));
  cv::putText(img, heading, {12, 26}, cv::FONT_HERSHEY_SIMPLEX, heading_scale, kAxis, 1,
              cv::LINE_AA);
  const int pw = width_px / 2, ph = (height_px - top) / 2;
  for (int k = 0; k < 4; ++k) {
    // Panel k: plot area inside margins for the tick labels.
    const int x0 = (k % 2) * pw + 70, x1 = (k % 2) * pw + pw - 20;
    const int y0 = top + (k / 2) * ph + 30, y1 = top + (k / 2) * ph + ph - 40;
    double lo = 1e300, hi = -1e300;
    for (const EpochRecord& r : log) {
      for (const LossValues* v : {&r.train, &r.val}) {
        lo = std::min(lo, Term(*v, k));
        hi = std::max(hi, Term(*v, k));
      }
    }
    if (log.empty()) lo = 0.0, hi = 1.0;
    if (hi - lo < 1e-12) hi = lo + std::max(1e-6, std::abs(lo) * 0.1);
    const double pad = 0.05 * (hi - lo);
    lo = std::max(0.0, lo - pad);
    hi += pad;
    const int last = log.empty() ? 1 : std::max(log.back().epoch, 2);
    const int first = log.empty() ? 0 : std::min(log.front().epoch, last - 1);
    auto px = [&](double epoch, double v) {
      return cv::Point(
          static_cast<int>(std::lround(x0 + (x1 - x0) * (epoch - first) / (last - first))),
          static_cast<int>(std::lround(y1 - (y1 - y0) * (v - lo) / (hi - lo))));
    };
    for (int t = 0; t <= 4; ++t) {
      const double v = lo + (hi - lo) * t / 4;
      const cv::Point p = px(first, v);
      cv::line(img, p, {x1, p.y}, kGrid, 1);
      cv::putText(img, Num(v, "%.4g"), {x0 - 64, p.y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.38, kAxis, 1,
                  cv::LINE_AA);
    }
    const int step = std::max(1, (last - first) / 8);
    for (int e = first; e <= last; e += step) {
      const cv::Point p = px(e, lo);
      cv::line(img, p, {p.x, p.y + 4}, kAxis, 1);
      cv::putText(img, std::to_string(e), {p.x - 6, p.y + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.38,
                  kAxis, 1, cv::LINE_AA);
    }
    cv::rectangle(img, {x0, y0}, {x1, y1}, kAxis, 1);
    if (best > 0) {
      for (int y = y0; y < y1; y += 8)
        cv::line(img, {px(best, lo).x, y}, {px(best, lo).x, y + 4}, kBest, 1);
    }
    for (int s = 0; s < 2; ++s) {
      std::vector<cv::Point> pts;
      for (const EpochRecord& r : log)
        pts.push_back(px(r.epoch, Term(s == 0 ? r.train : r.val, k)));
      const cv::Scalar color = s == 0 ? kTrain : kVal;
      if (pts.size() > 1) cv::polylines(img, pts, false, color, 2, cv::LINE_AA);
      for (const cv::Point& p : pts) cv::circle(img, p, 3, color, cv::FILLED, cv::LINE_AA);
    }
    cv::putText(img, std::string("loss: ") + kTermNames[k] + "   (x: epoch)", {x0, y0 - 10},
                cv::FONT_HERSHEY_SIMPLEX, 0.5, kAxis, 1, cv::LINE_AA);
    cv::putText(img, "train", {x1 - 150, y0 - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kTrain, 1,
                cv::LINE_AA);
    cv::putText(img, "val", {x1 - 95, y0 - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kVal, 1,
                cv::LINE_AA);
    cv::putText(img, "best", {x1 - 55, y0 - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.45, kBest, 1,
                cv::LINE_AA);
  }
  std::vector<uchar> png;
  if (!cv::imencode(".png", img, png)) throw common::Error(path + ": PNG encoding failed");
  common::WriteFileAtomically(
      path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

namespace {
double NowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
std::string Duration(double s) {
  char buf[32];
  const long t = std::lround(std::max(0.0, s));
  if (t >= 3600) {
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, t / 60 % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  }
  return buf;
}
}  // namespace

ProgressLine::ProgressLine(bool enabled, int epochs, int64_t batches_per_epoch)
    : enabled_(enabled),
      tty_(isatty(2) != 0),
      epochs_(epochs),
      per_epoch_(batches_per_epoch),
      start_s_(NowS()) {
  epoch_start_s_ = start_s_;
}

void ProgressLine::StartEpoch() { epoch_start_s_ = NowS(); }

void ProgressLine::Batch(int epoch, int batch, const LossValues& l, int samples) {
  const double now = NowS();
  ++batches_;
  samples_ += samples;
  const double train_s = train_s_ + (now - epoch_start_s_);
  if (!enabled_ || now - last_print_s_ < (tty_ ? 0.25 : 30.0)) return;
  last_print_s_ = now;
  // ETA: the remaining batches at this run's pace, plus one validation pass per epoch left
  // (at the last one's duration).
  const int64_t left = (epochs_ - epoch) * per_epoch_ + (per_epoch_ - batch);
  const double eta =
      left * train_s / std::max<int64_t>(batches_, 1) + (epochs_ - epoch + 1) * val_s_;
  std::fprintf(stderr,
               "%sepoch %d/%d batch %d/%lld  loss %.4f (ce %.4f xy %.4f conf %.4f)  "
               "%.1f samples/s  ETA %s%s",
               tty_ ? "\r" : "", epoch, epochs_, batch, static_cast<long long>(per_epoch_), l.total,
               l.ce, l.xy, l.conf, samples_ / std::max(train_s, 1e-9), Duration(eta).c_str(),
               tty_ ? "   " : "\n");  // spaces: overwrite a longer previous line
  open_ = tty_;
}

void ProgressLine::EpochDone(const EpochRecord& r, bool best, double val_s) {
  const double now = NowS();
  val_s_ = val_s;
  train_s_ += now - epoch_start_s_ - val_s;
  if (!enabled_) return;
  Break();
  std::fprintf(stderr,
               "epoch %d/%d: train %.4f (ce %.4f xy %.4f conf %.4f)  val %.4f (ce %.4f xy %.4f "
               "conf %.4f)  %.1f samples/s  %.1f s%s\n",
               r.epoch, epochs_, r.train.total, r.train.ce, r.train.xy, r.train.conf, r.val.total,
               r.val.ce, r.val.xy, r.val.conf, r.samples_per_s, r.epoch_s,
               best ? "  (best so far)" : "");
}

void ProgressLine::Break() {
  if (open_) std::fputc('\n', stderr);
  open_ = false;
}

}  // namespace navfeat::train
