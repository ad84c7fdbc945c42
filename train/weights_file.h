// The network weights file (".nvw"): everything little-endian,
//   "NVWT", u32 version (1),
//   u32 length + architecture description (NetworkConfig::Describe()),
//   u32 tensor count, per tensor: u32 length + name, 4 x i32 NCHW shape, float32 data,
//   u32 CRC-32 (zlib's) of every byte before it.
// Tensors are the network's StateTensors(): parameters and batch-norm running statistics
// under torch's state_dict names. Written atomically (temporary file + rename).
#ifndef NAVFEAT_TRAIN_WEIGHTS_FILE_H_
#define NAVFEAT_TRAIN_WEIGHTS_FILE_H_

#include <string>

#include "train/network.h"

namespace navfeat::train {

inline constexpr uint32_t kWeightsVersion = 1;

void SaveWeights(const std::string& path, Network& net);

// Loads into `net`. Errors name the file and what differs: truncated (where), wrong
// magic / version / checksum, another architecture (both descriptions), or a tensor
// whose name or shape differs from the network's.
void LoadWeights(const std::string& path, Network& net);

// The architecture stored in a weights file, to build the network that loads it.
NetworkConfig ReadWeightsConfig(const std::string& path);

// Inverse of NetworkConfig::Describe(); throws an Error naming `text` when malformed.
NetworkConfig ParseDescription(const std::string& text);

}  // namespace navfeat::train

#endif  // NAVFEAT_TRAIN_WEIGHTS_FILE_H_
