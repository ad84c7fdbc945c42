#include "infer/eval/detector_args.h"

#include "common/error.h"
#include "infer/eval/classical.h"

namespace navfeat::infer::eval {

using common::Error;

std::unique_ptr<FeatureDetector> MakeDetector(const DetectorArgs& a,
                                              std::optional<float> threshold) {
  if (a.detector == "classical") {
    if (!a.weights.empty()) throw Error("--weights is for --detector network only");
    ClassicalOptions o = ApplyClassicalSettings({}, a.set);
    o.threshold = threshold.value_or(kDefaultThreshold);
    return std::make_unique<ClassicalDetector>(o);
  }
  if (a.weights.empty()) throw Error("--detector network needs --weights FILE (.nvw)");
  if (!a.set.empty()) throw Error("--set is for --detector classical only");
  NetworkDetectorOptions o;
  o.threshold = threshold;
  o.threads = 1;
  if (!a.model.empty()) o.kind = ParseKnownModelKind(a.model);
  return std::make_unique<NetworkDetector>(a.weights, o);
}

std::vector<NamedDetector> ParseDetectorList(const std::vector<std::string>& list,
                                             const DetectorArgs& common) {
  std::vector<NamedDetector> out;
  for (const std::string& e : list) {
    NamedDetector d;
    d.args = common;
    if (e == "classical") {
      d.name = "classical";
      d.args.detector = "classical";
      d.args.weights.clear();
    } else {
      const size_t eq = e.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == e.size()) {
        throw Error("--detectors " + e + ": expected classical or NAME=WEIGHTS");
      }
      d.name = e.substr(0, eq);
      d.args.detector = "network";
      d.args.weights = e.substr(eq + 1);
      d.args.set.clear();
      const std::optional<ModelKind> k = ParseModelKind(d.name);
      d.args.model = k && *k != ModelKind::kUnknown ? d.name : "";
    }
    for (const NamedDetector& x : out) {
      if (x.name == d.name) throw Error("--detectors: " + d.name + " given twice");
    }
    out.push_back(std::move(d));
  }
  return out;
}

nn::ClassThresholds OperatingPoint(const DetectorArgs& a) {
  nn::ClassThresholds t;
  t.fill(static_cast<float>(a.threshold.value_or(kDefaultThreshold)));
  if (!a.threshold && a.detector == "network") {
    if (const auto frame = nn::ReadWeightsFrameThresholds(a.weights)) {
      t = *frame;
    } else if (const auto file = nn::ReadWeightsThresholds(a.weights)) {
      t = *file;
    }
  }
  return t;
}

nn::ClassThresholds TrackedOperatingPoint(const DetectorArgs& a) {
  nn::ClassThresholds t;
  t.fill(static_cast<float>(a.threshold.value_or(kDefaultThreshold)));
  if (!a.threshold && a.detector == "network") {
    if (const auto file = nn::ReadWeightsThresholds(a.weights)) t = *file;
  }
  return t;
}

}  // namespace navfeat::infer::eval
