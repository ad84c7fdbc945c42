// The network weights file (".nvw"): everything little-endian,
//   "NVWT", u32 version (4),
//   u32 length + architecture description (NetworkConfig::Describe()),
//   u32 length + model kind ("laser", "map", "combined" or "unknown"; version >= 2 only),
//   u32 count (0 or 3) + that many float32 detection thresholds on P(class), in class
//     order closed_room, open_room, corridor (version >= 3 only; 0: not calibrated),
//   u32 count (0 or 3) + float32 frame thresholds (version >= 4 only): the operating point
//     for single frames (Experiment One, a whole map annotated at once); the thresholds above
//     are the tracked one (navfeat run, Experiment Two),
//   u32 length + training record (version >= 4 only): text, one "key: value" per line —
//     what made the weights (samples, steps, CPU and wall time, data, options, the weights
//     it started from); empty when unknown,
//   u32 tensor count, per tensor: u32 length + name, 4 x i32 NCHW shape, float32 data,
//   u32 CRC-32 (zlib's) of every byte before it.
// Tensors are the network's StateTensors(): parameters and batch-norm running statistics
// under torch's state_dict names. Written atomically (temporary file + rename).
// Version 1 files (no model kind) still load; their kind reads as kUnknown. Version 1 and
// 2 files have no thresholds, version 1 to 3 files no training record.
// Model kinds and their inputs: laser = one branch on the laser image, map = one branch on
// the GMap image, combined = branch 0 on the laser image and branch 1 on the GMap image.
#ifndef NAVFEAT_NN_WEIGHTS_FILE_H_
#define NAVFEAT_NN_WEIGHTS_FILE_H_

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "nn/network.h"

namespace navfeat::nn {

inline constexpr uint32_t kWeightsVersion = 4;

// Per-class detection thresholds on P(class) = P(class | object) * P(object), in the
// class order of common::map::FeatureClass (closed_room, open_room, corridor); chosen on
// validation data by `navfeat eval thresholds` and kept with the weights they fit.
using ClassThresholds = std::array<float, 3>;

// The one model-kind enum of the project (infer/ and infer/eval/ use it too). The values
// are not stored (the file stores the name); laser, map, combined are 0, 1, 2 so that
// benchmarks can take the known kinds as a range.
enum class ModelKind { kLaser = 0, kMap = 1, kCombined = 2, kUnknown = 3 };
// "laser", "map", "combined", "unknown".
const char* ModelKindName(ModelKind kind);
// The inverse of ModelKindName; nullopt for any other text.
std::optional<ModelKind> ParseModelKind(const std::string& text);
// Branches of the network of a kind (2 for combined, 1 for laser / map, 0 for unknown).
int BranchesOf(ModelKind kind);

// Thresholds, when given, must be finite and in [0, 1].
void SaveWeights(const std::string& path, Network& net, ModelKind model = ModelKind::kUnknown,
                 const std::optional<ClassThresholds>& thresholds = std::nullopt,
                 const std::string& record = "",
                 const std::optional<ClassThresholds>& frame_thresholds = std::nullopt);

// Loads into `net`. Errors name the file and what differs: truncated (where), wrong
// magic / version / checksum, another architecture (both descriptions), or a tensor
// whose name or shape differs from the network's.
void LoadWeights(const std::string& path, Network& net);

// Warm start across the last trunk stride (a 5 x 5 model's weights into its 10 x 10 twin):
// the file's architecture must equal the network's but for trunk_last_stride; every
// tensor of the network is taken by name from the file (same shape), and the file's
// tensors the network has no place for (the stride-2 block's projection shortcut) are
// returned, so that the caller can say what was left. Errors as LoadWeights.
std::vector<std::string> LoadWeightsAcrossStride(const std::string& path, Network& net);

// The architecture stored in a weights file, to build the network that loads it.
NetworkConfig ReadWeightsConfig(const std::string& path);
// The model kind stored in a weights file (kUnknown for version 1 files).
ModelKind ReadWeightsModel(const std::string& path);
// The thresholds stored in a weights file (nullopt: none, as in every version 1 / 2 file).
std::optional<ClassThresholds> ReadWeightsThresholds(const std::string& path);

// The frame thresholds stored in a weights file (nullopt: none, as in every file before v4).
std::optional<ClassThresholds> ReadWeightsFrameThresholds(const std::string& path);
// The training record stored in a weights file ("" for version 1 to 3 files).
std::string ReadWeightsRecord(const std::string& path);

// Inverse of NetworkConfig::Describe(); throws an Error naming `text` when malformed.
NetworkConfig ParseDescription(const std::string& text);

}  // namespace navfeat::nn

#endif  // NAVFEAT_NN_WEIGHTS_FILE_H_
