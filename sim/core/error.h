#pragma once
// Errors that reach the user. An InputError means the user's input (a file, a key, a value, a
// flag) was wrong; the command line prints its message on one line and exits with status 2.

#include <stdexcept>
#include <string>

namespace millimap {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws InputError("<where>: <what>"), e.g. where = "configs/radar/awr1443.yaml:12: key 'cfar.mode'".
[[noreturn]] void ThrowInputError(const std::string& where, const std::string& what);

// Throws InputError naming `where` when `ok` is false.
inline void RequireInput(bool ok, const std::string& where, const std::string& what) {
  if (!ok) ThrowInputError(where, what);
}

}  // namespace millimap
