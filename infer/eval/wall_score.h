// Closed rooms on plain walls (Experiments Two / Three(a), docs/benchmarks.md): how often a
// run's tracked feature map puts a closed door where the wall it saw has none. The goal of
// Experiment Three(a) reads "fewer than one closed-room feature per 20 m of plain wall".
//
// Definition, for one run:
//   - plain wall seen: the length of the true map's wall surface (obstacle cells, unknown
//     ones included, with a free 4-neighbour) seen at some detector frame
//     (RunResult::seen_wall, infer/seen_walls.h: in the field of view and in sight from the
//     true pose; each cell stands for its length, exact for straight walls at any angle)
//     whose cells lie farther than plain_wall_margin_m from every label of the map (doors
//     in any state, corridor mouths; counted or not) and, with a split, in its region;
//   - closed rooms on plain walls: the tracked closed-room features of the scored map
//     (map_score.h: in the labels' frame by the score's alignment, in the split's region)
//     that matched no label and lie farther than plain_wall_margin_m from every label.
// Both are summed over runs; the rate is 20 m x count / metres (NaN without plain wall).
//
// Positions are in the labels' (world) frame, metres.
#ifndef NAVFEAT_INFER_EVAL_WALL_SCORE_H_
#define NAVFEAT_INFER_EVAL_WALL_SCORE_H_

#include <cstdint>
#include <string>
#include <vector>

#include "common/map/labels.h"
#include "infer/eval/map_score.h"
#include "infer/seen_walls.h"

namespace navfeat::infer::eval {

struct PlainWallCount {
  int64_t closed_rooms = 0;   // closed-room features on plain walls
  double plain_wall_m = 0.0;  // plain wall seen
  // Closed rooms per 20 m of plain wall; NaN without plain wall.
  double per_20m() const;
  PlainWallCount& operator+=(const PlainWallCount& o) {
    closed_rooms += o.closed_rooms;
    plain_wall_m += o.plain_wall_m;
    return *this;
  }
};

// The plain wall of `seen_wall` (rule above; options: split and plain_wall_margin_m).
double PlainWallM(const std::vector<WallSample>& seen_wall, const common::map::MapLabels& labels,
                  const MapScoreOptions& options);

// "closed rooms on plain walls: N over M m seen (R per 20 m)" (map.md).
std::string PlainWallLine(const PlainWallCount& c);

// Both figures of one scored pass: `score` is ScoreMap's result for the run's labels with
// the same options.
PlainWallCount ScorePlainWalls(const std::vector<WallSample>& seen_wall, const MapScore& score,
                               const common::map::MapLabels& labels,
                               const MapScoreOptions& options);

}  // namespace navfeat::infer::eval

#endif  // NAVFEAT_INFER_EVAL_WALL_SCORE_H_
