#include "nn/loss.h"

#include "nn/ops.h"

namespace navfeat::nn {

LossTerms DetectionLoss(Tape& t, Var out, const DetectionTargets& tg, LossWeights w) {
  LossTerms l;
  Var conf = ops::Sigmoid(t, ops::SliceChannels(t, out, 0, 1));
  Var xy = ops::Sigmoid(t, ops::SliceChannels(t, out, 1, 3));
  Var scores = ops::SliceChannels(t, out, 3, 6);
  l.conf = ops::Mse(t, conf, tg.conf, tg.conf_weight ? &*tg.conf_weight : nullptr);
  l.xy = ops::Mse(t, xy, tg.xy, &tg.conf);
  l.ce = ops::CrossEntropy(t, scores, tg.cls, tg.conf);
  l.total = ops::Add(t, ops::Add(t, ops::Scale(t, l.ce, w.ce), ops::Scale(t, l.xy, w.xy)),
                     ops::Scale(t, l.conf, w.conf));
  return l;
}

}  // namespace navfeat::nn
