#pragma once
// `millimap selfcheck`: checks with known answers that the libraries this build links work on
// this machine (libpng, Embree, libtorch), and that the bundled configs parse.

#include <functional>
#include <string>
#include <vector>

namespace millimap::experiments {

struct SelfcheckResult {
  std::string name;     // what was checked, e.g. "libpng round trip"
  std::string problem;  // empty when it passed, else what went wrong
  bool passed() const { return problem.empty(); }
};

// Every check, in order; an exception a check throws is its problem. `each`, when given, is
// called with each result as soon as it is known (a check that crashes the process leaves the
// earlier results printed).
std::vector<SelfcheckResult> RunSelfchecks(
    const std::function<void(const SelfcheckResult&)>& each = nullptr);

}  // namespace millimap::experiments
