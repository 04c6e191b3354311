#pragma once
// A fresh directory for one test, named after the test and the process (tests of one binary
// may run in parallel under CTest), removed with everything in it when the test ends, failed
// or not.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>
#include <system_error>

namespace specshade::test_support {

class TemporaryDirectory {
 public:
  TemporaryDirectory() {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = std::filesystem::temp_directory_path() /
            ("specshade_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(root_);
    std::filesystem::create_directories(root_);
  }
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;
  ~TemporaryDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(root_, ignored);
  }

  const std::filesystem::path& root() const { return root_; }
  std::string file(const std::string& name) const { return (root_ / name).string(); }
  // Names of everything in the directory (temporary files included: they start with '.').
  std::set<std::string> entries() const {
    std::set<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(root_)) names.insert(entry.path().filename().string());
    return names;
  }

 private:
  std::filesystem::path root_;
};

}  // namespace specshade::test_support
