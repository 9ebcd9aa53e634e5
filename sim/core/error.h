#pragma once
// Errors that reach the user, and the exit status each gives (sysexits.h where it has one):
//   0 success; 1 a check or threshold failed; 2 bad input (InputError: a file, key, value or
//   flag was wrong); 74 an I/O failure (IoError: a file could not be written, a disk is full);
//   70 an internal error (any other exception: a bug, never the user's fault).
// The command line prints the message on one line.

#include <stdexcept>
#include <string>

namespace millimap {

constexpr int kExitSuccess = 0;
constexpr int kExitCheckFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitSoftware = 70;  // EX_SOFTWARE
constexpr int kExitIoError = 74;   // EX_IOERR

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reading or writing failed for a reason outside the input's content: no space left, no
// permission, a vanished disk.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws InputError("<where>: <what>"), e.g. where = "configs/radar/awr1443.yaml:12: key
// 'cfar.mode'".
[[noreturn]] void ThrowInputError(const std::string& where, const std::string& what);

// Throws IoError("<path>: <what>").
[[noreturn]] void ThrowIoError(const std::string& path, const std::string& what);

// Throws InputError naming `where` when `ok` is false.
inline void RequireInput(bool ok, const std::string& where, const std::string& what) {
  if (!ok) ThrowInputError(where, what);
}

}  // namespace millimap
