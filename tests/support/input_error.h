#pragma once
// The message of the InputError that `f` throws, or "" when it throws none: for tests of the
// one-line errors users see.

#include <functional>
#include <string>

#include "sim/core/error.h"

namespace millimap::testing {

inline std::string InputErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace millimap::testing
