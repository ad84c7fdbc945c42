// ROS map_server YAML + image I/O. The pixel conversion replicates ROS 1 map_server's
// loadMapFromFile (see map_io.h); SaveMap inverts it through a 256-entry table so that
// LoadMap(SaveMap(g)) == g for every grid that the YAML's parameters can express.
#include "common/map/map_io.h"

#include <yaml-cpp/yaml.h>

#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>
#include <vector>

#include "common/atomic_file.h"
#include "common/error.h"

namespace navfeat::common::map {
namespace {

namespace fs = std::filesystem;
using common::FileError;

const char* const kKeys[] = {"image",           "resolution",  "origin", "negate",
                             "occupied_thresh", "free_thresh", "mode"};

std::string KeyWhere(const YAML::Node& node, const std::string& key) {
  const YAML::Mark mark = node.Mark();
  if (mark.line >= 0) return "line " + std::to_string(mark.line + 1) + ", key '" + key + "'";
  return "key '" + key + "'";
}

std::string ScalarText(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "nothing";
}

double GetDouble(const std::string& file, const YAML::Node& node, const std::string& key) {
  double v = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, v)) {
    throw FileError(file, KeyWhere(node, key), "expected a number, got " + ScalarText(node));
  }
  return v;
}

// A real double as the shortest text that reads back to the same value.
std::string Num(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

struct ImageHeader {
  int width = 0;
  int height = 0;
};

// Reads the size from a PNG IHDR or a PNM header without decoding, so that oversized or
// empty images are rejected with a precise message before OpenCV allocates anything.
std::optional<ImageHeader> SniffHeader(const std::string& bytes) {
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() >= 24 && std::memcmp(bytes.data(), kPng, 8) == 0) {
    auto be32 = [&](size_t at) {
      uint32_t v = 0;
      for (int i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
      return v;
    };
    const uint32_t w = be32(16), h = be32(20);
    return ImageHeader{static_cast<int>(std::min<uint32_t>(w, 1u << 30)),
                       static_cast<int>(std::min<uint32_t>(h, 1u << 30))};
  }
  if (bytes.size() >= 2 && bytes[0] == 'P' && bytes[1] >= '1' && bytes[1] <= '6') {
    // Tokens after the magic: width, height (comments start with '#').
    size_t i = 2;
    long vals[2] = {-1, -1};
    for (int k = 0; k < 2; ++k) {
      while (i < bytes.size()) {
        if (bytes[i] == '#') {
          while (i < bytes.size() && bytes[i] != '\n') ++i;
        } else if (std::isspace(static_cast<unsigned char>(bytes[i]))) {
          ++i;
        } else {
          break;
        }
      }
      long v = 0;
      size_t start = i;
      while (i < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[i])) &&
             v < (1L << 30)) {
        v = v * 10 + (bytes[i++] - '0');
      }
      if (i == start) return std::nullopt;
      vals[k] = v;
    }
    return ImageHeader{static_cast<int>(vals[0]), static_cast<int>(vals[1])};
  }
  return std::nullopt;
}

// Cell value of one pixel, exactly as ROS 1 map_server computes it. `sum` is the sum of
// the averaged channels, `n` their count, `alpha` the alpha byte (255 when there is none).
int8_t Convert(const MapInfo& info, int sum, int n, int alpha) {
  double color_avg = sum / static_cast<double>(n);
  if (info.negate) color_avg = 255 - color_avg;
  if (info.mode == MapMode::kRaw) {
    return static_cast<int8_t>(static_cast<uint8_t>(color_avg));
  }
  const double occ = (255 - color_avg) / 255.0;
  if (occ > info.occupied_thresh) return kOccupied;
  if (occ < info.free_thresh) return kFree;
  if (info.mode == MapMode::kTrinary || alpha < 1) return kUnknown;
  const double ratio = (occ - info.free_thresh) / (info.occupied_thresh - info.free_thresh);
  return static_cast<int8_t>(static_cast<uint8_t>(1 + 98 * ratio));
}

const char* ModeName(MapMode m) {
  switch (m) {
    case MapMode::kTrinary:
      return "trinary";
    case MapMode::kScale:
      return "scale";
    case MapMode::kRaw:
      return "raw";
  }
  return "trinary";
}

// The map YAML parsed, every key known and none twice, the required ones present (`seen`:
// the keys given).
YAML::Node ReadMapYaml(const std::string& yaml_path, std::set<std::string>& seen) {
  if (!fs::exists(yaml_path)) throw FileError(yaml_path, "", "map YAML file not found");
  const std::string text = common::ReadFile(yaml_path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw FileError(yaml_path, "line " + std::to_string(e.mark.line + 1),
                    "YAML syntax error: " + e.msg);
  }
  if (!root.IsMap()) {
    throw FileError(yaml_path, "", "expected a YAML mapping with map_server keys (image, ...)");
  }
  for (const auto& kv : root) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "?";
    const std::string where = KeyWhere(kv.first, key);
    if (std::find(std::begin(kKeys), std::end(kKeys), key) == std::end(kKeys)) {
      throw FileError(yaml_path, where,
                      "unknown key (expected image, resolution, origin, negate, "
                      "occupied_thresh, free_thresh, mode)");
    }
    if (!seen.insert(key).second) throw FileError(yaml_path, where, "duplicate key");
  }
  for (const char* key :
       {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"}) {
    if (!seen.count(key)) throw FileError(yaml_path, std::string("key '") + key + "'", "missing");
  }

  return root;
}

// The map_server fields other than the image, each checked (resolution > 0, finite origin,
// thresholds in [0, 1] with free < occupied, a known mode).
MapInfo ParseMapInfo(const std::string& yaml_path, const YAML::Node& root,
                     const std::set<std::string>& seen) {
  MapInfo info;
  const YAML::Node res = root["resolution"];
  info.resolution_m = GetDouble(yaml_path, res, "resolution");
  if (!std::isfinite(info.resolution_m) || info.resolution_m <= 0) {
    throw FileError(yaml_path, KeyWhere(res, "resolution"),
                    "expected a finite number > 0 (metres per pixel), got " + res.Scalar());
  }
  const YAML::Node origin = root["origin"];
  if (!origin.IsSequence() || origin.size() != 3) {
    throw FileError(yaml_path, KeyWhere(origin, "origin"),
                    "expected [x, y, yaw] (3 numbers), got " + ScalarText(origin));
  }
  for (int i = 0; i < 3; ++i) {
    info.origin[i] = GetDouble(yaml_path, origin[i], "origin");
    if (!std::isfinite(info.origin[i])) {
      throw FileError(yaml_path, KeyWhere(origin, "origin"), "expected finite numbers");
    }
  }
  const YAML::Node negate = root["negate"];
  if (negate.IsScalar() && (negate.Scalar() == "0" || negate.Scalar() == "1")) {
    info.negate = negate.Scalar() == "1";
  } else if (bool b; negate.IsScalar() && YAML::convert<bool>::decode(negate, b)) {
    info.negate = b;
  } else {
    throw FileError(yaml_path, KeyWhere(negate, "negate"),
                    "expected 0, 1, true or false, got " + ScalarText(negate));
  }
  for (const char* key : {"occupied_thresh", "free_thresh"}) {
    const YAML::Node n = root[key];
    const double v = GetDouble(yaml_path, n, key);
    if (!(v >= 0.0 && v <= 1.0)) {
      throw FileError(yaml_path, KeyWhere(n, key),
                      "expected a number in [0, 1], got " + n.Scalar());
    }
    (std::strcmp(key, "free_thresh") == 0 ? info.free_thresh : info.occupied_thresh) = v;
  }
  if (info.free_thresh >= info.occupied_thresh) {
    throw FileError(yaml_path, KeyWhere(root["free_thresh"], "free_thresh"),
                    "expected free_thresh < occupied_thresh (" + Num(info.occupied_thresh) +
                        "), got " + Num(info.free_thresh));
  }
  if (seen.count("mode")) {
    const YAML::Node mode = root["mode"];
    const std::string m = mode.IsScalar() ? mode.Scalar() : "";
    if (m == "trinary") {
      info.mode = MapMode::kTrinary;
    } else if (m == "scale") {
      info.mode = MapMode::kScale;
    } else if (m == "raw") {
      info.mode = MapMode::kRaw;
    } else {
      throw FileError(yaml_path, KeyWhere(mode, "mode"),
                      "expected trinary, scale or raw, got " + ScalarText(mode));
    }
  }

  return info;
}

// The image the YAML names (relative to the YAML's folder), read after its header was checked:
// PGM or PNG, at most kMaxImageSidePx per side, 8-bit gray, RGB or RGBA.
cv::Mat ReadMapImage(const std::string& yaml_path, const YAML::Node& root) {
  const YAML::Node image = root["image"];
  if (!image.IsScalar() || image.Scalar().empty()) {
    throw FileError(yaml_path, KeyWhere(image, "image"), "expected an image file name");
  }
  fs::path image_path(image.Scalar());
  if (image_path.is_relative()) image_path = fs::path(yaml_path).parent_path() / image_path;
  const std::string where = KeyWhere(image, "image");
  if (!fs::is_regular_file(image_path)) {
    throw FileError(yaml_path, where, "image file " + image_path.string() + " not found");
  }
  // Only the header is read here; OpenCV reads the file itself (one buffer fewer: fresh
  // pages are expensive, see docs/maps.md).
  std::string bytes(512, '\0');
  {
    std::ifstream in(image_path, std::ios::binary);
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    bytes.resize(static_cast<size_t>(in.gcount()));
  }
  if (bytes.empty()) {
    throw FileError(yaml_path, where, "image file " + image_path.string() + " is empty");
  }
  const std::optional<ImageHeader> header = SniffHeader(bytes);
  if (!header) {
    throw FileError(yaml_path, where,
                    "unsupported image " + image_path.string() + " (expected PGM or PNG)");
  }
  if (header->width <= 0 || header->height <= 0) {
    throw FileError(yaml_path, where,
                    "image " + image_path.string() + " is empty (" + std::to_string(header->width) +
                        " x " + std::to_string(header->height) + " px)");
  }
  if (header->width > kMaxImageSidePx || header->height > kMaxImageSidePx) {
    throw FileError(yaml_path, where,
                    "image " + image_path.string() + " is too large (" +
                        std::to_string(header->width) + " x " + std::to_string(header->height) +
                        " px; at most " + std::to_string(kMaxImageSidePx) + " px per side)");
  }
  const cv::Mat img = cv::imread(image_path.string(), cv::IMREAD_UNCHANGED);
  if (img.empty()) {
    throw FileError(yaml_path, where, "cannot decode image " + image_path.string());
  }
  const int channels = img.channels();
  if (img.depth() != CV_8U || (channels != 1 && channels != 3 && channels != 4)) {
    throw FileError(yaml_path, where,
                    "unsupported image " + image_path.string() + " (" +
                        std::to_string(img.elemSize1() * 8) + "-bit, " + std::to_string(channels) +
                        " channels; expected 8-bit gray, RGB or RGBA)");
  }
  return img;
}

// The grid of map_server's conversion of `img` (row 0 at the bottom, grid.h).
OccupancyGrid ToGrid(const cv::Mat& img, const MapInfo& info) {
  const int channels = img.channels();
  // map_server averages alpha in trinary mode and excludes it otherwise; in scale mode a
  // fully transparent pixel is unknown. (map_server also reads the blue byte of an RGB
  // image as "alpha"; we treat RGB as opaque instead.)
  const bool has_alpha = channels == 4;
  const int avg_n = (info.mode == MapMode::kTrinary || !has_alpha) ? channels : channels - 1;

  // The cell depends only on the channel sum (and, in scale mode, on full transparency),
  // so convert through a table: same values as Convert() per pixel, far fewer flops.
  std::vector<int8_t> by_sum(255 * avg_n + 1);
  for (int sum = 0; sum <= 255 * avg_n; ++sum) by_sum[sum] = Convert(info, sum, avg_n, 255);
  const bool transparent_unknown = has_alpha && info.mode == MapMode::kScale;
  OccupancyGrid grid(img.cols, img.rows, info, kUnknown);
  for (int j = 0; j < img.rows; ++j) {
    const uint8_t* row = img.ptr<uint8_t>(j);
    int8_t* out = &grid.at(0, img.rows - 1 - j);
    if (channels == 1) {
      for (int i = 0; i < img.cols; ++i) out[i] = by_sum[row[i]];
      continue;
    }
    for (int i = 0; i < img.cols; ++i) {
      const uint8_t* p = row + i * channels;
      int sum = 0;
      for (int k = 0; k < avg_n; ++k) sum += p[k];
      int8_t v = by_sum[sum];
      if (transparent_unknown && p[3] == 0 && v != kFree && v != kOccupied) v = kUnknown;
      out[i] = v;
    }
  }
  return grid;
}

}  // namespace

OccupancyGrid LoadMap(const std::string& yaml_path) {
  std::set<std::string> seen;
  const YAML::Node root = ReadMapYaml(yaml_path, seen);
  const MapInfo info = ParseMapInfo(yaml_path, root, seen);
  return ToGrid(ReadMapImage(yaml_path, root), info);
}

void SaveMap(const OccupancyGrid& grid, const std::string& yaml_path) {
  const MapInfo& info = grid.info();
  if (grid.width() <= 0 || grid.height() <= 0) {
    throw FileError(yaml_path, "", "cannot save an empty grid");
  }
  // Pixel for every cell value: map_saver's choice when it decodes back to the same value,
  // else the decodable pixel nearest to the linear grey level.
  std::array<int, 256> pixel_of;  // index: value + 128
  pixel_of.fill(-1);
  std::array<int8_t, 256> decoded;
  for (int px = 0; px < 256; ++px) decoded[px] = Convert(info, px, 1, 255);
  for (int v = -128; v < 128; ++v) {
    int preferred;
    if (info.mode == MapMode::kRaw) {
      preferred = static_cast<uint8_t>(static_cast<int8_t>(v));
      if (info.negate) preferred = 255 - preferred;
    } else {
      if (v == kUnknown) {
        preferred = 205;
      } else if (v == kFree) {
        preferred = 254;
      } else if (v == kOccupied) {
        preferred = 0;
      } else {
        preferred = static_cast<int>(std::lround(255.0 * (1.0 - std::clamp(v, 0, 100) / 100.0)));
      }
      if (info.negate) preferred = 255 - preferred;
    }
    int best = -1;
    for (int px = 0; px < 256; ++px) {
      if (decoded[px] != v) continue;
      if (best < 0 || std::abs(px - preferred) < std::abs(best - preferred)) best = px;
    }
    pixel_of[v + 128] = best;
  }
  // map_server's scale mode reads unknown only from fully transparent pixels, so a scale
  // map with unknown cells is saved as an RGBA PNG; everything else as map_saver's PGM.
  bool transparent_unknown = false;
  int unknown_px = -1;
  if (info.mode == MapMode::kScale &&
      std::find(grid.cells().begin(), grid.cells().end(), kUnknown) != grid.cells().end()) {
    transparent_unknown = true;
    for (int px = 0; px < 256; ++px) {
      if (Convert(info, 3 * px, 3, 0) == kUnknown &&
          (unknown_px < 0 || std::abs(px - 205) < std::abs(unknown_px - 205))) {
        unknown_px = px;
      }
    }
  }
  cv::Mat img(grid.height(), grid.width(), transparent_unknown ? CV_8UC4 : CV_8UC1);
  for (int j = 0; j < grid.height(); ++j) {
    const int iy = grid.height() - 1 - j;
    uint8_t* row = img.ptr<uint8_t>(j);
    for (int ix = 0; ix < grid.width(); ++ix) {
      const int8_t v = grid.at(ix, iy);
      int px = pixel_of[v + 128];
      int alpha = 255;
      if (transparent_unknown && v == kUnknown) px = unknown_px, alpha = 0;
      if (px < 0) {
        throw FileError(yaml_path, "cell (" + std::to_string(ix) + ", " + std::to_string(iy) + ")",
                        "value " + std::to_string(v) + " cannot be stored in mode " +
                            ModeName(info.mode) + " with these thresholds");
      }
      if (transparent_unknown) {
        uint8_t* p = row + 4 * ix;
        p[0] = p[1] = p[2] = static_cast<uint8_t>(px);
        p[3] = static_cast<uint8_t>(alpha);
      } else {
        row[ix] = static_cast<uint8_t>(px);
      }
    }
  }
  fs::path image_path(yaml_path);
  image_path.replace_extension(transparent_unknown ? ".png" : ".pgm");
  std::vector<uint8_t> encoded;
  if (!cv::imencode(image_path.extension().string(), img, encoded)) {
    throw FileError(image_path.string(), "", "cannot encode image");
  }
  const std::string image_bytes(encoded.begin(), encoded.end());
  std::ostringstream y;
  y << "image: " << image_path.filename().string() << "\n"
    << "mode: " << ModeName(info.mode) << "\n"
    << "resolution: " << Num(info.resolution_m) << "\n"
    << "origin: [" << Num(info.origin.x()) << ", " << Num(info.origin.y()) << ", "
    << Num(info.origin.z()) << "]\n"
    << "negate: " << (info.negate ? 1 : 0) << "\n"
    << "occupied_thresh: " << Num(info.occupied_thresh) << "\n"
    << "free_thresh: " << Num(info.free_thresh) << "\n";
  // Image first, so a YAML on disk never names a missing or stale-sized image.
  common::WriteFileAtomically(image_path.string(), image_bytes);
  common::WriteFileAtomically(yaml_path, y.str());
}

}  // namespace navfeat::common::map
