#include "infer/eval/calibrate.h"

#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "common/error.h"
#include "nn/network.h"

namespace navfeat::infer::eval {
namespace {

// The best-F1 threshold of a curve in [lo, hi], else 0.5 with the class recorded.
void Choose(const std::vector<PrPoint>& curve, int k, double lo, double hi, ChosenThresholds& c) {
  const double t = BestF1Threshold(curve, lo, hi, std::nan(""));
  if (std::isnan(t)) {
    c.thresholds[k] = kDefaultThreshold;
    c.uncalibrated.push_back(static_cast<FeatureClass>(k));
  } else {
    c.thresholds[k] = static_cast<float>(t);
  }
}

}  // namespace

std::vector<float> ParseThresholdGrid(const std::string& text) {
  std::vector<float> grid;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      size_t used = 0;
      const double v = std::stod(item, &used);
      if (used != item.size() || !(v >= 0.0 && v <= 1.0)) throw std::invalid_argument(item);
      grid.push_back(static_cast<float>(v));
    } catch (const std::exception&) {
      throw common::Error("--grid " + text + ": \"" + item + "\" is not a probability in [0, 1]");
    }
  }
  if (grid.empty() || text.back() == ',') {
    throw common::Error("--grid " + text + ": thresholds expected");
  }
  return grid;
}

ChosenThresholds ChooseOnFrames(const ScoredMatches& matches) {
  ChosenThresholds c;
  for (int k = 0; k < kNumClasses; ++k) {
    Choose(SweepThresholds(matches, static_cast<FeatureClass>(k)), k, 0.05, 0.95, c);
  }
  return c;
}

ChosenThresholds ChooseOnGrid(const std::vector<float>& grid,
                              const std::vector<MapExperimentResult>& results) {
  if (grid.size() != results.size()) {
    throw common::Error("ChooseOnGrid: " + std::to_string(grid.size()) + " thresholds but " +
                        std::to_string(results.size()) + " results");
  }
  ChosenThresholds c;
  for (int k = 0; k < kNumClasses; ++k) {
    std::vector<PrPoint> curve;
    for (size_t g = 0; g < grid.size(); ++g) {
      curve.push_back({grid[g], results[g].unexplored_summary[k].total});
    }
    Choose(curve, k, 0.0, 1.0, c);
  }
  return c;
}

void WriteWithThresholds(const std::string& weights, const std::string& out,
                         const nn::ClassThresholds& chosen, bool tracked, nn::ModelKind model) {
  nn::Network net(nn::ReadWeightsConfig(weights));
  nn::LoadWeights(weights, net);
  nn::ModelKind kind = nn::ReadWeightsModel(weights);
  if (kind == nn::ModelKind::kUnknown) kind = model;
  std::optional<nn::ClassThresholds> tracked_set = nn::ReadWeightsThresholds(weights);
  std::optional<nn::ClassThresholds> frame_set = nn::ReadWeightsFrameThresholds(weights);
  (tracked ? tracked_set : frame_set) = chosen;
  nn::SaveWeights(out, net, kind, tracked_set, nn::ReadWeightsRecord(weights), frame_set);
}

}  // namespace navfeat::infer::eval
