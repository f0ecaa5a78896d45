#pragma once
// Helpers shared by the landmark and project tests: a scratch folder and file writing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace ms::test {

// A fresh folder per test, under the GoogleTest temporary folder.
inline std::filesystem::path scratchFolder() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path folder = std::filesystem::path(::testing::TempDir()) / "morphosphere_landmarks" /
                                       (std::string(info->test_suite_name()) + "_" + info->name());
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

inline std::filesystem::path writeText(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  return path;
}

}  // namespace ms::test
