#include "common/map/map_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "common/error.h"

namespace navfeat::common::map {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

const char kStdKeys[] =
    "resolution: 0.5\norigin: [1.0, -2.0, 0.0]\nnegate: 0\n"
    "occupied_thresh: 0.65\nfree_thresh: 0.196\n";

class MapIoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("map_io_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& name, const std::string& content) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }
  // A binary PGM, rows top-down.
  std::string WritePgm(const std::string& name, int w, int h, const std::vector<int>& px) {
    std::string s = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
    for (int v : px) s.push_back(static_cast<char>(v));
    return Write(name, s);
  }
  // Loads and returns the error message ("" when it loads).
  std::string LoadError(const std::string& yaml) {
    try {
      LoadMap(yaml);
    } catch (const common::Error& e) {
      return e.what();
    }
    return "";
  }

  fs::path dir_;
};

TEST_F(MapIoTest, TrinaryPixelsAndRowOrder) {
  // Top row: occupied, free; bottom row: unknown, just-free (occ = 49/255 < 0.196).
  WritePgm("m.pgm", 2, 2, {0, 254, 205, 206});
  const OccupancyGrid g = LoadMap(Write("m.yaml", std::string("image: m.pgm\n") + kStdKeys));
  ASSERT_EQ(g.width(), 2);
  ASSERT_EQ(g.height(), 2);
  EXPECT_EQ(g.at(0, 1), kOccupied);  // image row 0 is grid row height-1
  EXPECT_EQ(g.at(1, 1), kFree);
  EXPECT_EQ(g.at(0, 0), kUnknown);
  EXPECT_EQ(g.at(1, 0), kFree);
  EXPECT_EQ(g.resolution_m(), 0.5);
  EXPECT_EQ(g.info().origin, Eigen::Vector3d(1.0, -2.0, 0.0));
  EXPECT_EQ(g.info().mode, MapMode::kTrinary);
}

TEST_F(MapIoTest, TrinaryThresholdsAreStrict) {
  // occ = (255 - p) / 255. p = 205: occ = 0.196078 > 0.196 -> unknown; p = 206: 0.19216
  // < 0.196 -> free. p = 89: occ = 0.65098 > 0.65 -> occupied; p = 90: 0.647 -> unknown.
  WritePgm("m.pgm", 4, 1, {205, 206, 89, 90});
  const OccupancyGrid g = LoadMap(Write("m.yaml", std::string("image: m.pgm\n") + kStdKeys));
  EXPECT_EQ(g.at(0, 0), kUnknown);
  EXPECT_EQ(g.at(1, 0), kFree);
  EXPECT_EQ(g.at(2, 0), kOccupied);
  EXPECT_EQ(g.at(3, 0), kUnknown);
}

TEST_F(MapIoTest, Negate) {
  WritePgm("m.pgm", 3, 1, {0, 255, 128});
  const OccupancyGrid g =
      LoadMap(Write("m.yaml",
                    "image: m.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 1\n"
                    "occupied_thresh: 0.65\nfree_thresh: 0.196\n"));
  EXPECT_TRUE(g.info().negate);
  EXPECT_EQ(g.at(0, 0), kFree);      // black is free when negated
  EXPECT_EQ(g.at(1, 0), kOccupied);  // white is occupied
  EXPECT_EQ(g.at(2, 0), kUnknown);
}

TEST_F(MapIoTest, ScaleMode) {
  // p = 140: occ = 115/255 = 0.45098; ratio = (0.45098-0.196)/(0.65-0.196) = 0.56163;
  // value = int(1 + 98 * 0.56163) = int(56.04) = 56. p = 89 (occ 0.65098) -> 100.
  // p = 144: occ = 0.43529, ratio 0.52708, 1 + 51.65 -> 52.
  WritePgm("m.pgm", 4, 1, {140, 89, 254, 144});
  const OccupancyGrid g =
      LoadMap(Write("m.yaml", std::string("image: m.pgm\nmode: scale\n") + kStdKeys));
  EXPECT_EQ(g.info().mode, MapMode::kScale);
  EXPECT_EQ(g.at(0, 0), 56);
  EXPECT_EQ(g.at(1, 0), kOccupied);
  EXPECT_EQ(g.at(2, 0), kFree);
  EXPECT_EQ(g.at(3, 0), 52);
}

TEST_F(MapIoTest, RawMode) {
  WritePgm("m.pgm", 3, 1, {0, 42, 255});
  const OccupancyGrid g =
      LoadMap(Write("m.yaml", std::string("image: m.pgm\nmode: raw\n") + kStdKeys));
  EXPECT_EQ(g.at(0, 0), 0);
  EXPECT_EQ(g.at(1, 0), 42);
  EXPECT_EQ(g.at(2, 0), -1);  // 255 as a signed byte, as map_server stores it
}

TEST_F(MapIoTest, RgbAndRgbaPngUseTheMeanOfChannels) {
  // BGR in OpenCV order; mean (0 + 0 + 255) / 3 = 85 -> occ 0.667 -> occupied.
  cv::Mat rgb(1, 2, CV_8UC3);
  rgb.at<cv::Vec3b>(0, 0) = {255, 0, 0};
  rgb.at<cv::Vec3b>(0, 1) = {254, 254, 254};
  cv::imwrite((dir_ / "rgb.png").string(), rgb);
  const OccupancyGrid g = LoadMap(Write("rgb.yaml", std::string("image: rgb.png\n") + kStdKeys));
  EXPECT_EQ(g.at(0, 0), kOccupied);
  EXPECT_EQ(g.at(1, 0), kFree);
  // RGBA, trinary: alpha joins the mean (map_server): (254*3 + 0) / 4 = 190.5 -> occ 0.253
  // -> unknown; opaque white -> free.
  cv::Mat rgba(1, 2, CV_8UC4);
  rgba.at<cv::Vec4b>(0, 0) = {254, 254, 254, 0};
  rgba.at<cv::Vec4b>(0, 1) = {254, 254, 254, 255};
  cv::imwrite((dir_ / "rgba.png").string(), rgba);
  const OccupancyGrid h = LoadMap(Write("rgba.yaml", std::string("image: rgba.png\n") + kStdKeys));
  EXPECT_EQ(h.at(0, 0), kUnknown);
  EXPECT_EQ(h.at(1, 0), kFree);
}

TEST_F(MapIoTest, ImageRelativeToYamlFolder) {
  fs::create_directories(dir_ / "sub" / "img");
  WritePgm("sub/img/m.pgm", 1, 1, {0});
  const OccupancyGrid g =
      LoadMap(Write("sub/m.yaml", std::string("image: img/m.pgm\n") + kStdKeys));
  EXPECT_EQ(g.at(0, 0), kOccupied);
}

OccupancyGrid MakeGrid(int w, int h, MapMode mode) {
  MapInfo info;
  info.resolution_m = 0.05;
  info.origin = Eigen::Vector3d(-3.125, 7.1, 0.3);
  info.mode = mode;
  OccupancyGrid g(w, h, info);
  for (int iy = 0; iy < h; ++iy) {
    for (int ix = 0; ix < w; ++ix) {
      const int k = (ix * 7 + iy * 13) % 3;
      int8_t v = k == 0 ? kFree : k == 1 ? kOccupied : kUnknown;
      if (mode == MapMode::kScale && (ix + iy) % 5 == 0) v = static_cast<int8_t>(1 + (ix * 3) % 99);
      if (mode == MapMode::kRaw) v = static_cast<int8_t>(ix * 31 + iy * 17);
      g.at(ix, iy) = v;
    }
  }
  return g;
}

TEST_F(MapIoTest, RoundTripOddSizesAllModes) {
  for (MapMode mode : {MapMode::kTrinary, MapMode::kScale, MapMode::kRaw}) {
    for (auto [w, h] : {std::pair{1, 1}, {3, 5}, {17, 9}, {101, 7}}) {
      const OccupancyGrid g = MakeGrid(w, h, mode);
      const std::string path = (dir_ / "rt.yaml").string();
      fs::remove(dir_ / "rt.pgm");
      fs::remove(dir_ / "rt.png");
      SaveMap(g, path);
      // Scale maps with unknown cells need transparency, hence PNG.
      const bool has_unknown = std::count(g.cells().begin(), g.cells().end(), kUnknown) > 0;
      EXPECT_TRUE(
          fs::exists(dir_ / (mode == MapMode::kScale && has_unknown ? "rt.png" : "rt.pgm")));
      const OccupancyGrid back = LoadMap(path);
      EXPECT_EQ(back.width(), w);
      EXPECT_EQ(back.height(), h);
      EXPECT_TRUE(back == g) << "mode " << static_cast<int>(mode) << " " << w << "x" << h;
    }
  }
}

TEST_F(MapIoTest, RoundTripNegatedAndOddThresholds) {
  OccupancyGrid g = MakeGrid(5, 3, MapMode::kScale);
  g.mutable_info().negate = true;
  g.mutable_info().occupied_thresh = 0.9;
  g.mutable_info().free_thresh = 0.05;
  SaveMap(g, (dir_ / "n.yaml").string());
  EXPECT_TRUE(LoadMap((dir_ / "n.yaml").string()) == g);
}

TEST_F(MapIoTest, SaveUsesMapSaverPixels) {
  MapInfo info;
  OccupancyGrid g(3, 1, info);
  g.at(0, 0) = kOccupied;
  g.at(1, 0) = kFree;
  g.at(2, 0) = kUnknown;
  SaveMap(g, (dir_ / "s.yaml").string());
  const cv::Mat img = cv::imread((dir_ / "s.pgm").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(img.type(), CV_8UC1);
  EXPECT_EQ(img.at<uint8_t>(0, 0), 0);
  EXPECT_EQ(img.at<uint8_t>(0, 1), 254);
  EXPECT_EQ(img.at<uint8_t>(0, 2), 205);
}

TEST_F(MapIoTest, SaveRejectsUnrepresentableValue) {
  OccupancyGrid g(1, 1, MapInfo{});  // trinary cannot hold 50
  g.at(0, 0) = 50;
  try {
    SaveMap(g, (dir_ / "bad.yaml").string());
    FAIL() << "expected an error";
  } catch (const common::Error& e) {
    EXPECT_THAT(e.what(), AllOf(HasSubstr("bad.yaml"), HasSubstr("cell (0, 0)")));
  }
  EXPECT_FALSE(fs::exists(dir_ / "bad.yaml"));
}

// --- bad input: one test each ---

TEST_F(MapIoTest, MissingYaml) {
  EXPECT_THAT(LoadError((dir_ / "nope.yaml").string()),
              AllOf(HasSubstr("nope.yaml"), HasSubstr("not found")));
}

TEST_F(MapIoTest, MissingImage) {
  const std::string y = Write("m.yaml", std::string("image: gone.pgm\n") + kStdKeys);
  EXPECT_THAT(LoadError(y), AllOf(HasSubstr("m.yaml"), HasSubstr("key 'image'"),
                                  HasSubstr("gone.pgm"), HasSubstr("not found")));
}

TEST_F(MapIoTest, YamlSyntaxErrorNamesLine) {
  const std::string y = Write("m.yaml", "image: m.pgm\nresolution: 0.05\norigin: [1, 2\n");
  EXPECT_THAT(LoadError(y),
              AllOf(HasSubstr("m.yaml"), HasSubstr("line "), HasSubstr("YAML syntax error")));
}

TEST_F(MapIoTest, MissingKey) {
  WritePgm("m.pgm", 1, 1, {0});
  const std::string y = Write("m.yaml",
                              "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"
                              "negate: 0\noccupied_thresh: 0.65\n");
  EXPECT_THAT(LoadError(y),
              AllOf(HasSubstr("m.yaml"), HasSubstr("key 'free_thresh'"), HasSubstr("missing")));
}

TEST_F(MapIoTest, UnknownKey) {
  WritePgm("m.pgm", 1, 1, {0});
  const std::string y = Write("m.yaml", std::string("image: m.pgm\nresolutoin: 2\n") + kStdKeys);
  EXPECT_THAT(LoadError(y), AllOf(HasSubstr("m.yaml"), HasSubstr("line 2, key 'resolutoin'"),
                                  HasSubstr("unknown key")));
}

TEST_F(MapIoTest, DuplicateKey) {
  WritePgm("m.pgm", 1, 1, {0});
  const std::string y = Write("m.yaml", std::string("image: m.pgm\n") + kStdKeys + "negate: 1\n");
  EXPECT_THAT(LoadError(y), AllOf(HasSubstr("key 'negate'"), HasSubstr("duplicate")));
}

TEST_F(MapIoTest, ResolutionNotPositive) {
  WritePgm("m.pgm", 1, 1, {0});
  for (const char* r : {"0", "-0.05", ".nan", "abc"}) {
    const std::string y =
        Write("m.yaml", std::string("image: m.pgm\nresolution: ") + r +
                            "\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
                            "free_thresh: 0.196\n");
    EXPECT_THAT(LoadError(y), AllOf(HasSubstr("m.yaml"), HasSubstr("line 2, key 'resolution'")))
        << r;
  }
}

TEST_F(MapIoTest, ThresholdOutsideUnitInterval) {
  WritePgm("m.pgm", 1, 1, {0});
  const std::string y = Write("m.yaml",
                              "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"
                              "negate: 0\noccupied_thresh: 1.5\nfree_thresh: 0.196\n");
  EXPECT_THAT(LoadError(y), AllOf(HasSubstr("key 'occupied_thresh'"), HasSubstr("[0, 1]")));
}

TEST_F(MapIoTest, FreeThresholdNotBelowOccupied) {
  WritePgm("m.pgm", 1, 1, {0});
  const std::string y = Write("m.yaml",
                              "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n"
                              "negate: 0\noccupied_thresh: 0.5\nfree_thresh: 0.5\n");
  EXPECT_THAT(LoadError(y),
              AllOf(HasSubstr("key 'free_thresh'"), HasSubstr("free_thresh < occupied_thresh")));
}

TEST_F(MapIoTest, BadOriginAndMode) {
  WritePgm("m.pgm", 1, 1, {0});
  std::string y = Write("m.yaml",
                        "image: m.pgm\nresolution: 0.05\norigin: [0, 0]\n"
                        "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  EXPECT_THAT(LoadError(y), AllOf(HasSubstr("key 'origin'"), HasSubstr("[x, y, yaw]")));
  y = Write("m.yaml", std::string("image: m.pgm\nmode: fuzzy\n") + kStdKeys);
  EXPECT_THAT(LoadError(y), AllOf(HasSubstr("key 'mode'"), HasSubstr("trinary, scale or raw")));
}

TEST_F(MapIoTest, UnsupportedImage) {
  Write("m.pgm", "GIF89a not a map");
  std::string y = Write("m.yaml", std::string("image: m.pgm\n") + kStdKeys);
  EXPECT_THAT(LoadError(y), AllOf(HasSubstr("key 'image'"), HasSubstr("unsupported image")));
  // 16-bit PGM: decodes but is not 8-bit.
  Write("m16.pgm", std::string("P5\n1 1\n65535\n") + std::string("\x01\x02", 2));
  y = Write("m16.yaml", std::string("image: m16.pgm\n") + kStdKeys);
  EXPECT_THAT(LoadError(y), AllOf(HasSubstr("key 'image'"), HasSubstr("16-bit")));
}

TEST_F(MapIoTest, ImageTooLarge) {
  // Only the header is read before the size check, so no big buffer is needed.
  Write("big.pgm", "P5\n" + std::to_string(kMaxImageSidePx + 1) + " 1\n255\n");
  const std::string y = Write("m.yaml", std::string("image: big.pgm\n") + kStdKeys);
  EXPECT_THAT(LoadError(y), AllOf(HasSubstr("too large"), HasSubstr("20000 px per side")));
}

TEST_F(MapIoTest, EmptyImage) {
  Write("e.pgm", "");
  std::string y = Write("m.yaml", std::string("image: e.pgm\n") + kStdKeys);
  EXPECT_THAT(LoadError(y), AllOf(HasSubstr("key 'image'"), HasSubstr("is empty")));
  Write("z.pgm", "P5\n0 0\n255\n");
  y = Write("z.yaml", std::string("image: z.pgm\n") + kStdKeys);
  EXPECT_THAT(LoadError(y), AllOf(HasSubstr("is empty"), HasSubstr("0 x 0 px")));
}

// Every map_server YAML among the third-party real maps loads, except two whose YAML
// names an image that is not shipped (checked to fail with the right message).
TEST(RealMaps, EveryYamlLoads) {
  const fs::path root = fs::path(NAVFEAT_SHARED_DIR) / "real-maps";
  if (!fs::exists(root)) GTEST_SKIP() << "no " << root << " (third-party data absent)";
  int loaded = 0;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".yaml") continue;
    const std::string p = e.path().string();
    const std::string name = e.path().filename().string();
    if (name == "UMIC_first_floor.yaml" || name == "tsc_2015.yaml") {
      // These name UMIC_first_floor.png / tsc.pgm, which the source repos do not ship.
      EXPECT_THROW(
          {
            try {
              LoadMap(p);
            } catch (const common::Error& err) {
              EXPECT_THAT(err.what(), HasSubstr("not found"));
              throw;
            }
          },
          common::Error);
      continue;
    }
    const OccupancyGrid g = LoadMap(p);
    EXPECT_GT(g.width(), 100) << p;
    EXPECT_GT(g.height(), 100) << p;
    EXPECT_GT(g.resolution_m(), 0.0) << p;
    ++loaded;
  }
  EXPECT_GE(loaded, 14);
}

}  // namespace
}  // namespace navfeat::common::map
