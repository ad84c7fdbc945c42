#include "infer/eval/tables.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/atomic_file.h"
#include "common/error.h"
#include "infer/eval/report.h"

namespace navfeat::infer::eval {

const std::map<std::string, PaperRow>& PaperTables() {
  // {recall}, {precision}, {f1} of closed_room, open_room, corridor, as printed.
  static const std::map<std::string, PaperRow> t = {
      {"III/val/Laser", {{0.84, 0.91, 0.77}, {0.83, 0.99, 0.98}, {0.84, 0.95, 0.86}}},
      {"III/val/Map", {{0.82, 0.89, 0.77}, {0.74, 0.99, 0.97}, {0.78, 0.94, 0.86}}},
      {"III/val/Combined", {{0.90, 0.95, 0.89}, {0.84, 0.98, 0.99}, {0.87, 0.96, 0.94}}},
      {"III/test/Laser", {{0.72, 0.85, 0.47}, {0.82, 0.99, 0.96}, {0.77, 0.91, 0.63}}},
      {"III/test/Map", {{0.68, 0.68, 0.46}, {0.65, 0.98, 0.95}, {0.67, 0.80, 0.62}}},
      {"III/test/Combined", {{0.78, 0.86, 0.48}, {0.80, 0.99, 0.97}, {0.79, 0.92, 0.64}}},
      {"IV/unexplored/Laser", {{0.75, 0.83, 0.74}, {0.83, 0.94, 0.95}, {0.79, 0.88, 0.83}}},
      {"IV/unexplored/Map", {{0.63, 0.79, 0.61}, {0.73, 0.80, 0.87}, {0.68, 0.80, 0.72}}},
      {"IV/unexplored/Combined", {{0.79, 0.84, 0.69}, {0.80, 0.92, 0.92}, {0.80, 0.88, 0.79}}},
      {"IV/explored/Laser", {{0.81, 0.85, 0.75}, {0.87, 0.95, 0.95}, {0.84, 0.90, 0.84}}},
      {"IV/explored/Map", {{0.72, 0.83, 0.69}, {0.82, 0.87, 0.98}, {0.77, 0.85, 0.81}}},
      {"IV/explored/Combined", {{0.85, 0.90, 0.75}, {0.86, 0.93, 0.93}, {0.86, 0.91, 0.83}}},
      {"V/real/Laser", {{0.96, 1.00, 0.60}, {0.96, 0.27, 1.00}, {0.96, 0.43, 0.71}}},
      {"V/real/Map", {{0.81, 0.67, 0.40}, {0.81, 0.11, 0.57}, {0.81, 0.19, 0.47}}},
      {"V/real/Combined", {{0.77, 1.00, 0.20}, {0.91, 0.33, 0.67}, {0.83, 0.50, 0.31}}},
  };
  return t;
}

namespace {

constexpr const char* kClasses[3] = {"closed_room", "open_room", "corridor"};
constexpr const char* kMetrics[3] = {"recall", "precision", "f1"};
// Our folder name and the paper's model name; the baseline has no paper row.
const std::array<std::pair<const char*, const char*>, 4> kDetectors = {
    {{"laser", "Laser"}, {"map", "Map"}, {"combined", "Combined"}, {"classical", nullptr}}};

std::optional<nlohmann::json> ReadJson(const std::string& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  try {
    return nlohmann::json::parse(common::ReadFile(path));
  } catch (const nlohmann::json::exception& e) {
    throw common::FileError(path, "", std::string("not valid JSON: ") + e.what());
  }
}

double Num(const nlohmann::json& j) { return j.is_number() ? j.get<double>() : std::nan(""); }

// j[k0][k1]...; null when a key is missing (const operator[] must not be used on those).
const nlohmann::json& At(const nlohmann::json& j, std::initializer_list<const char*> path) {
  static const nlohmann::json kNull;
  const nlohmann::json* x = &j;
  for (const char* k : path) {
    if (!x->is_object() || !x->contains(k)) return kNull;
    x = &(*x)[k];
  }
  return *x;
}

std::string Header() {
  std::string h = "| model |", sep = "|---|";
  for (const char* c : kClasses) {
    for (const char* m : {"R", "P", "F1"}) {
      h += std::string(" ") + c + " " + m + " |";
      sep += "---:|";
    }
  }
  return h + "\n" + sep + "\n";
}

std::string PaperCell(const char* model, const std::string& key, int metric, int cls) {
  if (model == nullptr) return "";
  const auto& t = PaperTables();
  const auto it = t.find(key + "/" + model);
  if (it == t.end()) return "";
  const PaperRow& r = it->second;
  const std::array<double, 3>& v = metric == 0 ? r.recall : metric == 1 ? r.precision : r.f1;
  return " (" + FormatMetric(v[cls]) + ")";
}

// `value(json, cls, metric)` gives our cell text.
template <typename F>
std::string Table(const std::string& key, const std::string& dir, const std::string& file,
                  F value) {
  std::ostringstream s;
  bool any = false;
  s << Header();
  for (const auto& [folder, model] : kDetectors) {
    const std::optional<nlohmann::json> j = ReadJson(dir + "/" + folder + "/" + file);
    if (!j) continue;
    any = true;
    s << "| " << (model ? model : "classical baseline") << " |";
    for (int c = 0; c < 3; ++c) {
      for (int m = 0; m < 3; ++m)
        s << " " << value(*j, c, m) << PaperCell(model, key, m, c) << " |";
    }
    s << "\n";
  }
  return any ? s.str() : "(not run)\n";
}

}  // namespace

std::string ComparisonTables(const std::string& results_dir) {
  std::ostringstream s;
  auto frame_value = [](const nlohmann::json& j, int c, int m) {
    return FormatMetric(Num(At(j, {"classes", kClasses[c], kMetrics[m]})));
  };
  auto map_value = [](const char* pass) {
    return [pass](const nlohmann::json& j, int c, int m) {
      const nlohmann::json& x = At(j, {pass, kClasses[c], kMetrics[m]});
      const nlohmann::json& runs = At(x, {"runs"});
      MeanStd ms{Num(At(x, {"mean"})), Num(At(x, {"std"})), runs.is_number() ? runs.get<int>() : 0};
      return FormatMeanStd(ms);
    };
  };
  s << "### Table III — Experiment One (frames, no tracking): ours (paper)\n\n";
  for (const char* split : {"val", "test"}) {
    s << "**" << split << "**\n\n"
      << Table(std::string("III/") + split, results_dir + "/frames",
               std::string(split) + "/frames.json", frame_value)
      << "\n";
  }
  s << "### Table IV — Experiment Two (tracked, test maps): ours mean ± std over seeds "
       "(paper)\n\n";
  for (const char* pass : {"unexplored", "explored"}) {
    s << "**" << pass << "**\n\n"
      << Table(std::string("IV/") + pass, results_dir + "/map", "map.json", map_value(pass))
      << "\n";
  }
  s << "### Table V — Experiment Three: ours on the labelled real maps, simulated (paper: a "
       "real robot in TASC1)\n\n"
    << Table("V/real", results_dir + "/real", "map.json", map_value("unexplored")) << "\n";
  return s.str();
}

}  // namespace navfeat::infer::eval
