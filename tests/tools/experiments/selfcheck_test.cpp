// The self-check (tools/experiments/selfcheck.h) in the source tree: every check passes here,
// each result is handed on as it is known, and they name the libraries they check.

#include "tools/experiments/selfcheck.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace millimap::experiments {
namespace {

TEST(RunSelfchecks, EveryCheckPassesInTheSourceTreeAndIsHandedOnInOrder) {
  std::vector<std::string> seen;
  const std::vector<SelfcheckResult> results =
      RunSelfchecks([&seen](const SelfcheckResult& r) { seen.push_back(r.name); });
  ASSERT_EQ(results.size(), 4u);
  ASSERT_EQ(seen.size(), results.size());
  for (size_t i = 0; i < results.size(); ++i) {
    EXPECT_EQ(seen[i], results[i].name);
    EXPECT_TRUE(results[i].passed()) << results[i].name << ": " << results[i].problem;
  }
  EXPECT_EQ(results[0].name, "bundled configs parse");
  EXPECT_EQ(results[1].name, "libpng round trip");
  EXPECT_EQ(results[3].name.rfind("libtorch ", 0), 0u) << results[3].name;
}

TEST(SelfcheckResult, PassesOnlyWithoutAProblem) {
  EXPECT_TRUE((SelfcheckResult{"a", ""}).passed());
  EXPECT_FALSE((SelfcheckResult{"a", "broken"}).passed());
}

}  // namespace
}  // namespace millimap::experiments
