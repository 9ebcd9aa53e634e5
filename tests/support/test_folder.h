#pragma once
// A folder of the running test's own for the files it writes: ctest runs tests in parallel, and
// two runs of the suite may share a machine, so no two tests or processes share a path. The
// process's folders are removed when its tests pass; a failure's files stay, for reading.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>

namespace millimap::testing {

// <tmp>/millimap_tests/<pid>: every folder this process's tests write.
inline std::filesystem::path ProcessTestRoot() {
  return std::filesystem::temp_directory_path() / "millimap_tests" / std::to_string(::getpid());
}

// <tmp>/millimap_tests/<pid>/<Suite>.<Test>[/<name>], emptied and created on each call.
inline std::string TestFolder(const std::string& name = "") {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string test = info == nullptr ? "no_test" : std::string(info->test_suite_name()) + "." +
                                                       info->name();
  for (char& c : test) {
    if (c == '/') c = '_';  // parameterised tests: "Suite/Name.Test/0"
  }
  std::filesystem::path dir = ProcessTestRoot() / test;
  if (!name.empty()) dir /= name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// After the last test: removes ProcessTestRoot() if every test passed (a full suite run writes
// gigabytes), or says where a failure's files are.
class TestFolderCleanup : public ::testing::Environment {
 public:
  void TearDown() override {
    const std::filesystem::path root = ProcessTestRoot();
    std::error_code error;
    if (!std::filesystem::exists(root, error)) return;
    if (::testing::UnitTest::GetInstance()->Passed()) {
      std::filesystem::remove_all(root, error);
    } else {
      std::cerr << "test files kept in " << root.string() << "\n";
    }
  }
};

inline ::testing::Environment* const kTestFolderCleanup =
    ::testing::AddGlobalTestEnvironment(new TestFolderCleanup);

}  // namespace millimap::testing
