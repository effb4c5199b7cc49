#pragma once
// Scratch directories of a test process: created fresh, removed when the process ends with
// every test passed (after a failure they stay, to look at).

#include <gtest/gtest.h>

#include <unistd.h>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace sph::test {

class ScratchDirs {
 public:
  static ScratchDirs& instance() {
    static ScratchDirs dirs;  // constructed after gtest's UnitTest, so destroyed before it
    return dirs;
  }
  /// TMPDIR/breakwater_test_<name>_<pid>, empty (one per process: ctest runs tests in
  /// parallel processes).
  std::filesystem::path fresh(const std::string& name) {
    const auto dir = std::filesystem::temp_directory_path() /
                     ("breakwater_test_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    dirs_.push_back(dir);
    return dir;
  }
  ScratchDirs(const ScratchDirs&) = delete;
  ScratchDirs& operator=(const ScratchDirs&) = delete;
  ~ScratchDirs() {
    const ::testing::UnitTest* unit = ::testing::UnitTest::GetInstance();
    if (unit->failed_test_count() > 0 || unit->ad_hoc_test_result().Failed()) return;
    for (const auto& dir : dirs_) {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  }

 private:
  ScratchDirs() = default;
  std::vector<std::filesystem::path> dirs_;
};

}  // namespace sph::test
