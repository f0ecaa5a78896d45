#pragma once
// A scratch folder per test process, <temp>/<prefix><pid>, removed after a run in which every test
// passed (kept after a failure, for inspection).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace ms::test {

class ProcessScratch {
public:
  // Registers the removal with GoogleTest; define one per test program, at namespace scope.
  explicit ProcessScratch(const std::string& prefix)
      : root_(std::filesystem::temp_directory_path() / (prefix + std::to_string(::getpid()))) {
    ::testing::AddGlobalTestEnvironment(new Cleanup(root_));
  }

  // `name` under the root, emptied and created.
  std::filesystem::path fresh(const std::string& name) const {
    const std::filesystem::path dir = root_ / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
  }

private:
  class Cleanup : public ::testing::Environment {
  public:
    explicit Cleanup(std::filesystem::path root) : root_(std::move(root)) {}
    void TearDown() override {
      if (::testing::UnitTest::GetInstance()->Failed()) return;
      std::error_code ignored;
      std::filesystem::remove_all(root_, ignored);
    }

  private:
    std::filesystem::path root_;
  };
  std::filesystem::path root_;
};

}  // namespace ms::test
