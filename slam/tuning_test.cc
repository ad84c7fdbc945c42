#include "slam/tuning.h"

#include <gtest/gtest.h>

#include "common/error.h"

namespace navfeat::slam {
namespace {

TEST(TuningTest, SetsDoubleAndIntKnobs) {
  Options o;
  ApplySets({"front_prior_xy=12.5", "submap_keyframes=7"}, &o);
  EXPECT_EQ(o.front_end.prior_xy_per_m2, 12.5);
  EXPECT_EQ(o.submap_keyframes, 7);
}

TEST(TuningTest, RejectsUnknownNameAndBadNumber) {
  Options o;
  EXPECT_THROW(ApplySets({"no_such_knob=1"}, &o), common::Error);
  EXPECT_THROW(ApplySets({"submap_keyframes=abc"}, &o), common::Error);
  EXPECT_THROW(ApplySets({"submap_keyframes"}, &o), common::Error);
  try {
    ApplySets({"bogus=1"}, &o);
  } catch (const common::Error& e) {
    EXPECT_NE(std::string(e.what()).find("front_prior_xy"), std::string::npos);
  }
}

TEST(TuningTest, SplitsCommaLists) {
  EXPECT_EQ(SplitSets("a=1,,b=2"), (std::vector<std::string>{"a=1", "b=2"}));
  EXPECT_TRUE(SplitSets("").empty());
}

}  // namespace
}  // namespace navfeat::slam
