// Crash-safe file output: everything is written to "<path>.tmp.<pid>" and renamed over
// <path> only once it is complete and flushed, so a reader never sees a half-written
// file and an interrupted run leaves the old file (or none) behind.
#ifndef NAVFEAT_COMMON_ATOMIC_FILE_H_
#define NAVFEAT_COMMON_ATOMIC_FILE_H_

#include <functional>
#include <ostream>
#include <string>
#include <string_view>

namespace navfeat::common {

// Calls `write` with a binary stream on a temporary file beside `path`, then renames it
// to `path`. On any failure (including an exception from `write`) the temporary file is
// removed and an Error naming `path` is thrown. Creates missing parent folders.
void WriteFileAtomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// Convenience for content already in memory.
void WriteFileAtomically(const std::string& path, std::string_view content);

// Reads a whole file; an Error naming the file if it cannot be opened or read.
std::string ReadFile(const std::string& path);

}  // namespace navfeat::common

#endif  // NAVFEAT_COMMON_ATOMIC_FILE_H_
