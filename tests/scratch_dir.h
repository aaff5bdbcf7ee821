#pragma once
// A per-test scratch folder under the build tree, emptied at the start of each use.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace volpaint::testing {

inline std::filesystem::path scratch_dir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    auto dir = std::filesystem::path(VOLPAINT_SCRATCH_DIR) /
               (std::string(info->test_suite_name()) + "." + info->name());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

}  // namespace volpaint::testing
