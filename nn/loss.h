// The detection loss of the paper (eq. 2-3), built from the primitive ops:
//   L = 0.61 CE(class scores, cells holding a feature)
//     + 0.14 MSE(sigmoid(x, y), those cells)
//     + 0.25 MSE(sigmoid(confidence), all cells)  [or a weighted mean, see conf_weight]
// on the network output [N,6,G,G] (channel 0 confidence, 1-2 x, y, 3-5 class scores).
// Targets per cell: conf 1 where a feature's centre lies in the cell else 0 (it is also
// the mask of the other two terms), x, y in (0, 1) from the cell's top-left corner, and
// the class index 0..2 (stored as float).
#ifndef NAVFEAT_NN_LOSS_H_
#define NAVFEAT_NN_LOSS_H_

#include <optional>

#include "nn/tape.h"

namespace navfeat::nn {

struct DetectionTargets {
  Tensor conf;  // [N,1,G,G]
  Tensor xy;    // [N,2,G,G]
  Tensor cls;   // [N,1,G,G]
  // [N,1,G,G] or none. The confidence term's weight per cell: it becomes the weighted mean
  // sum(w * d^2) / sum(w). None: every cell 1, the paper's plain mean. The trainer puts 0 on
  // cells holding only unobservable labels and its positive weight on positives.
  std::optional<Tensor> conf_weight;
};

struct LossWeights {
  float ce = 0.61f, xy = 0.14f, conf = 0.25f;
};

struct LossTerms {
  Var total, ce, xy, conf;
};

LossTerms DetectionLoss(Tape& t, Var out, const DetectionTargets& targets, LossWeights w = {});

}  // namespace navfeat::nn

#endif  // NAVFEAT_NN_LOSS_H_
