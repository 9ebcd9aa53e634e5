#include "sim/core/error.h"

namespace millimap {

void ThrowInputError(const std::string& where, const std::string& what) {
  throw InputError(where.empty() ? what : where + ": " + what);
}

}  // namespace millimap
