#include "dataset/augment.h"

#include <gtest/gtest.h>

#include <limits>

#include "common/random.h"

namespace navfeat::dataset {
namespace {

using common::Rng;

LocalMap FreeMap(int n, double res) {
  LocalMap m;
  m.height_px = m.width_px = n;
  m.resolution_m = res;
  m.cells.assign(static_cast<size_t>(n) * n, 0);
  return m;
}

TEST(AugmentTest, OccupancyEncoding) {
  EXPECT_EQ(EncodeOccupancy(-1), 0.5f);
  EXPECT_EQ(EncodeOccupancy(0), 0.0f);
  EXPECT_EQ(EncodeOccupancy(100), 1.0f);
  EXPECT_EQ(EncodeOccupancy(25), 0.25f);
}

TEST(AugmentTest, SimilarityAppliesAndInverts) {
  Similarity t;
  t.rotation_rad = M_PI / 2;
  t.scale = 2.0;
  t.translation_m = {1.0, -1.0};
  const Eigen::Vector2d q = t.Apply({1.0, 0.0});  // forward -> left, doubled, shifted
  EXPECT_NEAR(q.x(), 1.0, 1e-12);
  EXPECT_NEAR(q.y(), 1.0, 1e-12);
  EXPECT_TRUE(t.Invert(q).isApprox(Eigen::Vector2d(1.0, 0.0)));
}

TEST(AugmentTest, SampledAugmentationStaysInRange) {
  const AugmentOptions o;
  Rng rng(3);
  for (int i = 0; i < 1000; ++i) {
    const Similarity t = SampleAugmentation(o, rng);
    ASSERT_LE(std::abs(t.rotation_rad), o.max_rotation_rad);
    ASSERT_LE(std::abs(t.translation_m.x()), 1.6);
    ASSERT_LE(std::abs(t.translation_m.y()), 1.6);
    ASSERT_GE(t.scale, 0.8);
    ASSERT_LE(t.scale, 1.2);
  }
  Rng a(9), b(9);
  const Similarity ta = SampleAugmentation(o, a), tb = SampleAugmentation(o, b);
  EXPECT_EQ(ta.rotation_rad, tb.rotation_rad);
  EXPECT_EQ(ta.scale, tb.scale);
}

TEST(AugmentTest, IdentityAtSourceResolutionCopiesTheMap) {
  LocalMap m = FreeMap(8, 0.5);
  m.at(0, 0) = 100;
  m.at(3, 5) = -1;
  m.at(7, 2) = 40;
  const InputOptions in{4.0, 8};
  std::vector<float> out(64);
  ResampleLocalMap(m, Similarity{}, in, out.data());
  for (int r = 0; r < 8; ++r) {
    for (int c = 0; c < 8; ++c) EXPECT_EQ(out[r * 8 + c], EncodeOccupancy(m.at(r, c))) << r << c;
  }
}

TEST(AugmentTest, TranslationAndRotationMoveTheMapByWholePixels) {
  LocalMap m = FreeMap(8, 0.5);
  for (int k = 0; k < 64; ++k) m.cells[k] = static_cast<int8_t>(k);
  const InputOptions in{4.0, 8};
  std::vector<float> out(64);
  Similarity forward;
  forward.translation_m = {1.0, 0.0};  // content moves 2 px up
  ResampleLocalMap(m, forward, in, out.data());
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 8; ++c) EXPECT_EQ(out[r * 8 + c], EncodeOccupancy(m.at(r + 2, c)));
  }
  EXPECT_EQ(out[7 * 8 + 3], 0.5f);  // beyond the local map: unknown
  Similarity turn;
  turn.rotation_rad = M_PI / 2;  // counter-clockwise: out(r, c) = src(c, N-1-r)
  ResampleLocalMap(m, turn, in, out.data());
  for (int r = 0; r < 8; ++r) {
    for (int c = 0; c < 8; ++c) {
      EXPECT_NEAR(out[r * 8 + c], EncodeOccupancy(m.at(c, 7 - r)), 1e-6) << r << " " << c;
    }
  }
}

// A labelled point: a 3 x 3 occupied block in the GMap and a laser hit at the point. After
// any transform, the occupied laser pixel is the one holding the moved label, and the
// GMap block's intensity centroid sits on the moved label.
TEST(AugmentTest, LabelledPointMovesExactlyWithTheImages) {
  const double res = 0.05;
  LocalMap m = FreeMap(320, res);
  const int pr = 140, pc = 180;  // the label's pixel: inside the crop after any transform
  for (int dr = -1; dr <= 1; ++dr) {
    for (int dc = -1; dc <= 1; ++dc) m.at(pr + dr, pc + dc) = 100;
  }
  FrameFeature label;
  label.position_m = ImageToRobot({pc + 0.5, pr + 0.5}, 320, 320, res);
  ASSERT_TRUE(label.position_m.isApprox(Eigen::Vector2d(0.975, -1.025)));
  LaserScan scan;
  scan.sensor_pose = {0.2, 0.1, 0.3};
  const Eigen::Vector2d d = label.position_m - scan.sensor_pose.head<2>();
  scan.angles_rad = {static_cast<float>(std::atan2(d.y(), d.x()) - 0.3)};
  scan.ranges_m = {static_cast<float>(d.norm())};
  const InputOptions in;
  const double out_res = in.resolution_m();
  Rng rng(42);
  for (int trial = 0; trial < 20; ++trial) {
    const Similarity t = trial == 0 ? Similarity{} : SampleAugmentation(AugmentOptions{}, rng);
    const Eigen::Vector2d moved = TransformFeatures({label}, t)[0].position_m;
    EXPECT_TRUE(moved.isApprox(t.Apply(label.position_m)));
    const Eigen::Vector2d uv = RobotToImage(moved, in.size_px, in.size_px, out_res);
    std::vector<float> laser(in.size_px * in.size_px), gmap(laser.size());
    RasterizeScan(scan, t, in, laser.data());
    ResampleLocalMap(m, t, in, gmap.data());
    int occupied = 0;
    for (int r = 0; r < in.size_px; ++r) {
      for (int c = 0; c < in.size_px; ++c) {
        if (laser[r * in.size_px + c] != kOccupiedValue) continue;
        ++occupied;
        EXPECT_EQ(c, static_cast<int>(std::floor(uv.x()))) << trial;
        EXPECT_EQ(r, static_cast<int>(std::floor(uv.y()))) << trial;
      }
    }
    EXPECT_EQ(occupied, 1) << trial;
    // Centroid of the block (background free = 0, so the values are the weights) within
    // 0.6 m of the brightest pixel.
    const size_t peak = std::max_element(gmap.begin(), gmap.end()) - gmap.begin();
    const Eigen::Vector2d peak_uv(peak % in.size_px + 0.5, peak / in.size_px + 0.5);
    Eigen::Vector2d sum(0, 0);
    double weight = 0;
    for (int r = 0; r < in.size_px; ++r) {
      for (int c = 0; c < in.size_px; ++c) {
        const Eigen::Vector2d p(c + 0.5, r + 0.5);
        if ((p - peak_uv).norm() * out_res > 0.6) continue;
        sum += gmap[r * in.size_px + c] * p;
        weight += gmap[r * in.size_px + c];
      }
    }
    const Eigen::Vector2d centroid = ImageToRobot(sum / weight, in.size_px, in.size_px, out_res);
    EXPECT_LT((centroid - moved).norm(), 0.2 * out_res)
        << trial << " " << centroid.transpose() << " vs " << moved.transpose();
  }
}

// Independent reference: a pixel is free iff a beam's segment overlaps its square over a
// positive length, occupied iff it holds a hit; compared with the traversal on every pixel.
bool SegmentCrossesSquare(Eigen::Vector2d a, Eigen::Vector2d b, double x0, double y0) {
  double t0 = 0, t1 = 1;
  const Eigen::Vector2d d = b - a;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() - x0, x0 + 1 - a.x(), a.y() - y0, y0 + 1 - a.y()};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
    } else if (p[k] < 0) {
      t0 = std::max(t0, q[k] / p[k]);
    } else {
      t1 = std::min(t1, q[k] / p[k]);
    }
  }
  return t1 - t0 > 1e-9;
}

TEST(AugmentTest, LaserRasterAgreesWithTheScan) {
  LaserScan scan;
  scan.range_min_m = 0.1f;
  scan.range_max_m = 6.0f;
  scan.sensor_pose = {0.213, 0.071, 0.1};
  const int beams = 37;
  for (int i = 0; i < beams; ++i) {
    scan.angles_rad.push_back(static_cast<float>(-2.3 + 4.6 * i / (beams - 1)));
    scan.ranges_m.push_back(static_cast<float>(0.4 + 0.09 * ((i * 7) % 23)));
  }
  scan.ranges_m[3] = 6.0f;                                     // max range: free, no hit
  scan.ranges_m[9] = std::numeric_limits<float>::quiet_NaN();  // dropout: free, no hit
  scan.ranges_m[15] = std::numeric_limits<float>::infinity();  // no return
  scan.ranges_m[20] = 0.05f;                                   // below range_min: ignored
  const InputOptions in{4.0, 40};
  const double res = in.resolution_m();
  Similarity t;
  t.rotation_rad = 0.37;
  t.scale = 1.13;
  t.translation_m = {0.31, -0.52};
  std::vector<float> raster(in.size_px * in.size_px);
  RasterizeScan(scan, t, in, raster.data());
  const Eigen::Vector2d o = RobotToImage(t.Apply(scan.sensor_pose.head<2>()), 40, 40, res);
  std::vector<Eigen::Vector2d> ends, hits;
  for (int i = 0; i < beams; ++i) {
    if (i == 20) continue;
    const float r = scan.ranges_m[i];
    const bool hit = std::isfinite(r) && r < scan.range_max_m;
    const double len = hit ? r : scan.range_max_m;
    const double th = scan.sensor_pose.z() + scan.angles_rad[i];
    const Eigen::Vector2d e = scan.sensor_pose.head<2>() + len * Eigen::Vector2d(cos(th), sin(th));
    ends.push_back(RobotToImage(t.Apply(e), 40, 40, res));
    if (hit) hits.push_back(ends.back());
  }
  int free = 0, occupied = 0;
  for (int r = 0; r < 40; ++r) {
    for (int c = 0; c < 40; ++c) {
      float expect = kUnknownValue;
      for (const Eigen::Vector2d& e : ends) {
        if (SegmentCrossesSquare(o, e, c, r)) expect = kFreeValue;
      }
      for (const Eigen::Vector2d& h : hits) {
        if (std::floor(h.x()) == c && std::floor(h.y()) == r) expect = kOccupiedValue;
      }
      free += expect == kFreeValue;
      occupied += expect == kOccupiedValue;
      EXPECT_EQ(raster[r * 40 + c], expect) << "pixel " << r << ", " << c;
    }
  }
  EXPECT_GT(free, 200);  // the test must exercise something
  EXPECT_GT(occupied, 20);
  EXPECT_LE(occupied, beams - 4);
}

}  // namespace
}  // namespace navfeat::dataset
