#include "infer/eval/tables.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "common/atomic_file.h"

namespace navfeat::infer::eval {
namespace {

TEST(PaperTablesTest, AsPrinted) {
  const auto& t = PaperTables();
  EXPECT_EQ(t.size(), 15u);
  // The issue quotes Combined test F1 0.79 / 0.92 / 0.64.
  EXPECT_EQ(t.at("III/test/Combined").f1, (std::array<double, 3>{0.79, 0.92, 0.64}));
  EXPECT_EQ(t.at("IV/explored/Map").precision, (std::array<double, 3>{0.82, 0.87, 0.98}));
  EXPECT_EQ(t.at("V/real/Laser").recall, (std::array<double, 3>{0.96, 1.0, 0.6}));
}

TEST(ComparisonTablesTest, OursBesideThePapers) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("navfeat_tables_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  common::WriteFileAtomically(
      (dir / "frames/laser/val/frames.json").string(),
      R"({"classes": {"closed_room": {"recall": 0.5, "precision": 0.25, "f1": null},
                      "open_room": {"recall": 1, "precision": 1, "f1": 1},
                      "corridor": {"recall": 0, "precision": 0, "f1": 0}}})");
  common::WriteFileAtomically(
      (dir / "map/classical/map.json").string(),
      R"({"unexplored": {"closed_room": {"recall": {"mean": 0.5, "std": 0.1, "runs": 3}}}})");
  const std::string md = ComparisonTables(dir.string());
  EXPECT_NE(md.find("| Laser | 0.50 (0.84) | 0.25 (0.83) | – (0.84) | 1.00 (0.91) |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| classical baseline | 0.50 ± 0.10 | – | – |"), std::string::npos) << md;
  EXPECT_NE(md.find("(not run)"), std::string::npos);  // test split, explored of others, V
  std::filesystem::remove_all(dir);
  common::WriteFileAtomically((dir / "real/map/map.json").string(), "{broken");
  EXPECT_THROW(ComparisonTables(dir.string()), std::exception);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace navfeat::infer::eval
