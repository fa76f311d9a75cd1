// A scratch path no other test process can share: ctest runs tests in parallel, and other
// checkouts may run the same test at the same time.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace granary::testing {

inline std::filesystem::path unique_temp_path(const std::string& stem, const std::string& extension = "") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string test = info ? std::string(info->test_suite_name()) + "." + info->name() : "none";
  std::string safe = test;
  for (char& c : safe) {
    if (c == '/') c = '_';
  }
  return std::filesystem::temp_directory_path() / (stem + "_" + safe + "_" + std::to_string(::getpid()) + extension);
}

}  // namespace granary::testing
