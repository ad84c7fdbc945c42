#include "common/map/labels.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/error.h"

namespace navfeat::common::map {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

class LabelsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("labels_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& content) {
    const std::string path = (dir_ / "l.yaml").string();
    std::ofstream(path) << content;
    return path;
  }
  std::string LoadError(const std::string& content) {
    try {
      LoadLabels(Write(content));
    } catch (const common::Error& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

MapLabels Sample() {
  MapLabels l;
  l.map = "../maps/office_1.yaml";
  l.whole_map = Split::kTrain;
  Feature d;
  d.id = "d1";
  d.cls = FeatureClass::kOpenRoom;
  Doorway door;
  door.jamb_a_m = {1.0, 2.0};
  door.jamb_b_m = {1.9, 2.0};
  door.hinge = Jamb::kB;
  door.swing = Side::kRight;
  door.room = Side::kRight;
  door.room_mapped = false;
  door.panel_in_map = true;
  door.panel_angle_deg = 62.5;
  d.door = door;
  d.position_m = {1.45, 2.0};
  l.features.push_back(d);
  Feature c;
  c.id = "c1";
  c.cls = FeatureClass::kCorridor;
  c.position_m = {0.1 + 0.2, -7.0 / 3.0};  // values without a short decimal form
  c.intersection = "x1";
  l.features.push_back(c);
  l.regions.push_back({Split::kTest, {{0, 0}, {4, 0}, {4, 3}, {0, 3}}});
  return l;
}

TEST_F(LabelsTest, RoundTripIsExact) {
  const MapLabels l = Sample();
  const std::string path = (dir_ / "rt.yaml").string();
  SaveLabels(l, path);
  EXPECT_TRUE(LoadLabels(path) == l);
  MapLabels empty;
  empty.map = "m.yaml";
  SaveLabels(empty, path);
  EXPECT_TRUE(LoadLabels(path) == empty);
}

TEST_F(LabelsTest, TextIsWhatSaveWritesAndTakesCommentsBefore) {
  const MapLabels l = Sample();
  const std::string path = (dir_ / "t.yaml").string();
  SaveLabels(l, path);
  std::ifstream in(path);
  const std::string saved((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(LabelsText(l, path), saved);
  const std::string with_header = "# a draft\n# second line\n" + LabelsText(l, path);
  EXPECT_TRUE(LoadLabels(Write(with_header)) == l);
}

TEST_F(LabelsTest, HandWrittenFileWithDefaults) {
  const MapLabels l = LoadLabels(Write(R"(version: 1
map: ../maps/a.yaml
features:
  - id: door-7
    class: closed_room
    door: {jamb_a: [0, 0], jamb_b: [0, 1]}
  - {id: c.2, class: corridor, position: [3, 4], intersection: x1}
)"));
  EXPECT_EQ(l.map, "../maps/a.yaml");
  EXPECT_FALSE(l.whole_map.has_value());
  ASSERT_EQ(l.features.size(), 2u);
  const Feature& d = l.features[0];
  EXPECT_EQ(d.id, "door-7");
  EXPECT_EQ(d.cls, FeatureClass::kClosedRoom);
  EXPECT_EQ(d.position_m, Eigen::Vector2d(0, 0.5));  // jamb midpoint by default
  ASSERT_TRUE(d.door.has_value());
  EXPECT_EQ(d.door->width_m(), 1.0);
  EXPECT_EQ(d.door->hinge, Jamb::kA);
  EXPECT_TRUE(d.door->room_mapped);
  EXPECT_FALSE(d.door->panel_in_map);
  EXPECT_EQ(l.features[1].intersection, "x1");
}

TEST_F(LabelsTest, SplitAtRegionsThenWholeMap) {
  MapLabels l;
  l.regions.push_back({Split::kTest, {{0, 0}, {2, 0}, {2, 2}, {0, 2}}});
  // An L-shaped (concave) region: the notch (3, 1.5) is outside it.
  l.regions.push_back({Split::kVal, {{2, 0}, {4, 0}, {4, 1}, {3, 1}, {3, 2}, {2, 2}}});
  EXPECT_EQ(l.SplitAt({1, 1}), Split::kTest);
  EXPECT_EQ(l.SplitAt({2.5, 1.5}), Split::kVal);
  EXPECT_EQ(l.SplitAt({3.5, 0.5}), Split::kVal);
  EXPECT_EQ(l.SplitAt({3.5, 1.5}), std::nullopt);
  EXPECT_EQ(l.SplitAt({2.0, 1.0}), Split::kVal);  // shared edge: exactly one region (right)
  l.whole_map = Split::kTrain;
  EXPECT_EQ(l.SplitAt({3.5, 1.5}), Split::kTrain);
  EXPECT_EQ(l.SplitAt({-1, -1}), Split::kTrain);
}

TEST_F(LabelsTest, MissingFile) {
  try {
    LoadLabels((dir_ / "none.yaml").string());
    FAIL();
  } catch (const common::Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("none.yaml"));
  }
}

TEST_F(LabelsTest, SyntaxErrorNamesLine) {
  EXPECT_THAT(LoadError("version: 1\nmap: a\nfeatures: [\n"),
              AllOf(HasSubstr("l.yaml"), HasSubstr("line "), HasSubstr("syntax")));
}

TEST_F(LabelsTest, WrongVersion) {
  EXPECT_THAT(LoadError("version: 2\nmap: a\n"),
              AllOf(HasSubstr("l.yaml"), HasSubstr("key 'version'"), HasSubstr("expected 1")));
  EXPECT_THAT(LoadError("map: a\n"), AllOf(HasSubstr("key 'version'"), HasSubstr("missing")));
}

TEST_F(LabelsTest, UnknownTopLevelKey) {
  EXPECT_THAT(LoadError("version: 1\nmap: a\nfeatuers: []\n"),
              AllOf(HasSubstr("line 3"), HasSubstr("key 'featuers'"), HasSubstr("unknown key")));
}

TEST_F(LabelsTest, FeatureErrorsNameIndexIdAndKey) {
  const std::string head =
      "version: 1\nmap: a\nfeatures:\n  - {id: ok, class: corridor, "
      "position: [0, 0]}\n";
  EXPECT_THAT(LoadError(head + "  - {id: d2, class: room, position: [0, 0]}\n"),
              AllOf(HasSubstr("features[1] (id 'd2')"), HasSubstr("key 'class'"),
                    HasSubstr("closed_room, open_room or corridor")));
  EXPECT_THAT(LoadError(head + "  - {id: d2, class: corridor, position: [0]}\n"),
              AllOf(HasSubstr("features[1] (id 'd2')"), HasSubstr("key 'position'"),
                    HasSubstr("[x_m, y_m]")));
  EXPECT_THAT(LoadError(head + "  - {id: d2, class: corridor, position: [0, zz]}\n"),
              AllOf(HasSubstr("key 'position'"), HasSubstr("'zz'")));
  EXPECT_THAT(
      LoadError(head + "  - {id: d2, class: corridor}\n"),
      AllOf(HasSubstr("features[1] (id 'd2')"), HasSubstr("key 'position'"), HasSubstr("missing")));
  EXPECT_THAT(LoadError(head + "  - {class: corridor, position: [0, 0]}\n"),
              AllOf(HasSubstr("features[1]"), HasSubstr("key 'id'"), HasSubstr("missing")));
  EXPECT_THAT(LoadError(head + "  - {id: 'a b', class: corridor, position: [0, 0]}\n"),
              AllOf(HasSubstr("key 'id'"), HasSubstr("letters")));
  EXPECT_THAT(LoadError(head + "  - {id: d2, class: corridor, position: [0, 0], colour: red}\n"),
              AllOf(HasSubstr("features[1] (id 'd2')"), HasSubstr("key 'colour'"),
                    HasSubstr("unknown key")));
}

TEST_F(LabelsTest, DoorErrors) {
  const std::string head = "version: 1\nmap: a\nfeatures:\n";
  EXPECT_THAT(
      LoadError(head + "  - {id: d1, class: open_room, door: {jamb_a: [0, 0]}}\n"),
      AllOf(HasSubstr("features[0] (id 'd1')"), HasSubstr("key 'jamb_b'"), HasSubstr("missing")));
  EXPECT_THAT(
      LoadError(head + "  - {id: d1, class: open_room, door: {jamb_a: [0, 0], jamb_b: [1, 0], "
                       "swing: up}}\n"),
      AllOf(HasSubstr("(id 'd1')"), HasSubstr("key 'door.swing'"), HasSubstr("left or right")));
  EXPECT_THAT(
      LoadError(head + "  - {id: d1, class: open_room, door: {jamb_a: [0, 0], jamb_b: [1, 0], "
                       "panel_angle_deg: 200}}\n"),
      AllOf(HasSubstr("key 'door.panel_angle_deg'"), HasSubstr("0..180")));
  EXPECT_THAT(
      LoadError(head + "  - {id: d1, class: open_room, door: {jamb_a: [0, 0], jamb_b: [1, 0], "
                       "room_mapped: maybe}}\n"),
      AllOf(HasSubstr("key 'door.room_mapped'"), HasSubstr("true or false")));
  EXPECT_THAT(LoadError(head + "  - {id: c1, class: corridor, position: [0, 0], door: {}}\n"),
              AllOf(HasSubstr("(id 'c1')"), HasSubstr("key 'door'"), HasSubstr("no door")));
  EXPECT_THAT(
      LoadError(head + "  - {id: d1, class: closed_room, position: [0, 0], intersection: x}\n"),
      AllOf(HasSubstr("(id 'd1')"), HasSubstr("key 'intersection'")));
}

TEST_F(LabelsTest, RegionErrors) {
  const std::string head = "version: 1\nmap: a\nregions:\n";
  EXPECT_THAT(
      LoadError(head + "  - {split: dev, polygon: [[0, 0], [1, 0], [1, 1]]}\n"),
      AllOf(HasSubstr("regions[0]"), HasSubstr("key 'split'"), HasSubstr("train, val or test")));
  EXPECT_THAT(LoadError(head + "  - {split: test, polygon: [[0, 0], [1, 0]]}\n"),
              AllOf(HasSubstr("regions[0]"), HasSubstr("key 'polygon'"), HasSubstr("at least 3")));
  EXPECT_THAT(LoadError(head + "  - {split: test, polygon: [[0, 0], [1, 0], [1]]}\n"),
              AllOf(HasSubstr("regions[0]"), HasSubstr("key 'polygon[2]'")));
  EXPECT_THAT(LoadError("version: 1\nmap: a\nsplit: all\n"),
              AllOf(HasSubstr("key 'split'"), HasSubstr("train, val or test")));
}

TEST(FeatureClassTest, Names) {
  EXPECT_STREQ(ToString(FeatureClass::kClosedRoom), "closed_room");
  EXPECT_STREQ(ToString(FeatureClass::kOpenRoom), "open_room");
  EXPECT_STREQ(ToString(FeatureClass::kCorridor), "corridor");
  EXPECT_EQ(FeatureClassFromString("open_room"), FeatureClass::kOpenRoom);
  EXPECT_EQ(FeatureClassFromString("Open_room"), std::nullopt);
  EXPECT_STREQ(ToString(Split::kVal), "val");
  EXPECT_EQ(SplitFromString("test"), Split::kTest);
}

}  // namespace
}  // namespace navfeat::common::map
