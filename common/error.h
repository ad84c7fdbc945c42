// The one exception type of navfeat's libraries. Libraries never exit(): they throw
// an Error whose message names the file, the place in it and what was expected, and
// the `navfeat` executable prints it and returns a non-zero status.
#ifndef NAVFEAT_COMMON_ERROR_H_
#define NAVFEAT_COMMON_ERROR_H_

#include <stdexcept>
#include <string>

namespace navfeat::common {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

// "FILE: WHERE: WHAT" — the layout every bad-input message follows. `where` may be
// empty ("FILE: WHAT"), e.g. when the whole file is missing.
inline Error FileError(const std::string& file, const std::string& where, const std::string& what) {
  return Error(where.empty() ? file + ": " + what : file + ": " + where + ": " + what);
}

}  // namespace navfeat::common

#endif  // NAVFEAT_COMMON_ERROR_H_
