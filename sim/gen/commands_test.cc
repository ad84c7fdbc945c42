#include "sim/gen/commands.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/error.h"

namespace navfeat::sim::gen {
namespace {

namespace fs = std::filesystem;

void Parse(std::vector<std::string> args) {
  CLI::App app;
  RegisterCommands(app);
  std::vector<const char*> argv = {"navfeat"};
  for (const std::string& a : args) argv.push_back(a.c_str());
  app.parse(static_cast<int>(argv.size()), argv.data());
}

TEST(GenerateCommandTest, WritesTheMapTheLabelsAndAPreview) {
  const fs::path dir = fs::path(::testing::TempDir()) / "gen_cmd";
  fs::remove_all(dir);
  Parse({"map", "generate", "--seed", "4", "--size", "24x20", "--split", "regions", "--name", "x",
         "--out", dir.string(), "--preview", (dir / "x.png").string()});
  EXPECT_TRUE(fs::exists(dir / "x.yaml"));
  EXPECT_TRUE(fs::exists(dir / "x.pgm"));
  EXPECT_TRUE(fs::exists(dir / "x.labels.yaml"));
  EXPECT_TRUE(fs::exists(dir / "x.png"));
}

TEST(GenerateCommandTest, BadArgumentsAreErrors) {
  const std::string out = (fs::path(::testing::TempDir()) / "gen_cmd_bad").string();
  EXPECT_THROW(Parse({"map", "generate", "--size", "big", "--out", out}), common::Error);
  EXPECT_THROW(Parse({"map", "generate", "--split", "half", "--out", out}), common::Error);
  EXPECT_THROW(Parse({"map", "generate", "--style", "castle", "--out", out}), common::Error);
  EXPECT_THROW(Parse({"map", "generate", "--seed", "1"}), CLI::ParseError);  // --out missing
}

}  // namespace
}  // namespace navfeat::sim::gen
