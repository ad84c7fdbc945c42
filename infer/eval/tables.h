// Our result tables beside the paper's (Nikdel & Vaughan, Tables III, IV and V), built
// from the JSON files `navfeat eval frames` and `navfeat eval map` write.
//
// Results folder layout (scripts/regenerate-benchmarks writes it):
//   RESULTS/frames/<detector>/<split>/frames.json   Experiment One (split val, test)
//   RESULTS/map/<detector>/map.json                 Experiment Two (unexplored, explored)
//   RESULTS/real/<detector>/map.json                Experiment Three(a), simulated real maps
// <detector> is laser, map, combined (the paper's models) or classical (our baseline).
// A missing file leaves its rows out. Each cell reads "ours (paper)"; ours are means over
// seeds where the experiment has seeds. The paper's figures are those printed in its
// tables (copied here; they are the reference, not our results).
#ifndef NAVFEAT_INFER_EVAL_TABLES_H_
#define NAVFEAT_INFER_EVAL_TABLES_H_

#include <array>
#include <map>
#include <optional>
#include <string>

namespace navfeat::infer::eval {

// Recall, precision, F1 for closed_room, open_room, corridor.
struct PaperRow {
  std::array<double, 3> recall, precision, f1;
};

// The paper's tables: key "<table>/<part>/<model>", e.g. "III/val/Laser", "IV/unexplored/Map",
// "V/real/Combined".
const std::map<std::string, PaperRow>& PaperTables();

// The markdown of Tables III–V side by side with ours from `results_dir`.
std::string ComparisonTables(const std::string& results_dir);

}  // namespace navfeat::infer::eval

#endif  // NAVFEAT_INFER_EVAL_TABLES_H_
