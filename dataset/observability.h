// When a label is observable in a network input: the rule that decides which labels are
// training targets (dataset/loader.h) and which count in "observable labels" scores
// (infer/eval/frames.h).
//
// Rule (docs/dataset.md, "Observable labels"): a label is observable in an input image when,
// of the image's pixels whose centres lie within radius_m of the label position, at least
// min_known_fraction are known (occupancy farther than unknown_tolerance from the unknown
// value 0.5, augment.h encoding). Pixels outside the image do not count either way. A
// closed door seen from its corridor has the corridor's free pixels and the wall's occupied
// ones in that disc; a door or junction behind a wall, or beyond the scan's reach, has none.
// A label whose disc has no pixel inside the image at all is not observable.
//
// Which input decides (ObservedIn): the laser image for the Laser model, the GMap image for
// the Map model, either of the two for the Combined model (it sees both), or every label in
// the crop (kAll: the paper's targets, no rule).
//
// Image layout: dataset/frame.h (robot forward = image up, robot left = image left),
// size_px x size_px pixels of res_m metres, row-major.
#ifndef NAVFEAT_DATASET_OBSERVABILITY_H_
#define NAVFEAT_DATASET_OBSERVABILITY_H_

#include <Eigen/Core>
#include <optional>
#include <string>

namespace navfeat::dataset {

struct ObservabilityOptions {
  double radius_m = 0.5;
  double min_known_fraction = 0.2;
  float unknown_tolerance = 0.05f;
};

enum class ObservedIn { kAll, kLaser, kGmap, kLaserOrGmap };
// "all", "laser", "gmap", "laser-or-gmap".
const char* ObservedInName(ObservedIn which);
std::optional<ObservedIn> ParseObservedIn(const std::string& text);

// The fraction of known pixels within radius_m of p_m (robot frame); 0 when no pixel
// centre of the image lies within the radius.
double KnownFraction(const float* image, int size_px, double res_m, const Eigen::Vector2d& p_m,
                     const ObservabilityOptions& options = {});

bool ObservableIn(const float* image, int size_px, double res_m, const Eigen::Vector2d& p_m,
                  const ObservabilityOptions& options = {});

// The rule for a model's inputs; laser / gmap may be null when `which` does not read them.
bool LabelObservable(ObservedIn which, const float* laser, const float* gmap, int size_px,
                     double res_m, const Eigen::Vector2d& p_m,
                     const ObservabilityOptions& options = {});

}  // namespace navfeat::dataset

#endif  // NAVFEAT_DATASET_OBSERVABILITY_H_
