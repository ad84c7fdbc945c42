// The training log: one record per epoch with every loss term for the training and the
// validation pass, written as DIR/log.csv and plotted as DIR/curves.png.
//
// log.csv columns (header line first, one row per epoch, '.' decimals, 6 significant
// digits for losses):
//   epoch,steps,train_total,train_ce,train_xy,train_conf,val_total,val_ce,val_xy,val_conf,
//   samples_per_s,epoch_s,wall_s
// epoch counts from 1; steps = training batches so far; samples_per_s = training samples
// per second of the epoch's training pass; epoch_s = the epoch's training + validation
// time, wall_s = the sum of epoch_s so far (including earlier runs of a resumed training).
// Only the last three columns depend on the machine; every other byte is a function of the
// training command.
//
// curves.png: one panel per loss term (total, ce, xy, conf), loss against epoch, training
// in blue and validation in red, the best (lowest validation total) epoch marked.
#ifndef NAVFEAT_TRAIN_CURVES_H_
#define NAVFEAT_TRAIN_CURVES_H_

#include <cstdint>
#include <string>
#include <vector>

namespace navfeat::train {

struct LossValues {
  double total = 0.0, ce = 0.0, xy = 0.0, conf = 0.0;
};

struct EpochRecord {
  int epoch = 0;
  int64_t steps = 0;
  LossValues train, val;
  double samples_per_s = 0.0;
  double epoch_s = 0.0;
  double wall_s = 0.0;
};

// The whole log.csv text of `log`.
std::string FormatLogCsv(const std::vector<EpochRecord>& log);
// Parses log.csv text (as written by FormatLogCsv); errors name `file` and the line.
std::vector<EpochRecord> ParseLogCsv(const std::string& text, const std::string& file);

// The epoch (1-based) with the lowest validation total, the earliest on ties; 0 if empty.
int BestEpoch(const std::vector<EpochRecord>& log);

// Renders the curves (see above) to a PNG of width_px x height_px, written atomically.
void PlotCurves(const std::string& path, const std::vector<EpochRecord>& log,
                const std::string& title, int width_px = 1200, int height_px = 800);

// The progress line on stderr: epoch, batch, running loss terms, samples/s, ETA. On a
// terminal it is redrawn in place (at most 4 times a second); otherwise (a log file) one
// line every 30 s. A summary line ends every epoch.
class ProgressLine {
 public:
  ProgressLine(bool enabled, int epochs, int64_t batches_per_epoch);
  void StartEpoch();  // before the epoch's first batch
  void Batch(int epoch, int batch, const LossValues& running, int samples);
  void EpochDone(const EpochRecord& r, bool best, double val_s);
  void Break();  // ends a line drawn in place (before an error message)

 private:
  bool enabled_, tty_, open_ = false;
  int epochs_;
  int64_t per_epoch_;
  double start_s_, last_print_s_ = -1e9, train_s_ = 0.0, val_s_ = 0.0;
  double epoch_start_s_ = 0.0;
  int64_t batches_ = 0, samples_ = 0;
};

}  // namespace navfeat::train

#endif  // NAVFEAT_TRAIN_CURVES_H_
