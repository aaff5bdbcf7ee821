// Where a volume's session lives by default (trainer/engine/session_location.h): under
// $XDG_DATA_HOME/volpaint/sessions, one file per volume hash.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "scratch_dir.h"
#include "trainer/engine/session_location.h"

namespace volpaint {
namespace {

TEST(SessionLocation, OneFilePerVolumeUnderXdgDataHome) {
    const auto dir = testing::scratch_dir();
    const char* before = std::getenv("XDG_DATA_HOME");
    const std::string saved = before ? before : "";
    setenv("XDG_DATA_HOME", dir.c_str(), 1);
    const std::string a = default_session_path("XXH64:0123456789abcdef");
    const std::string b = default_session_path("XXH64:fedcba9876543210");
    if (before)
        setenv("XDG_DATA_HOME", saved.c_str(), 1);
    else
        unsetenv("XDG_DATA_HOME");
    EXPECT_EQ(a, (dir / "volpaint" / "sessions" / "XXH64_0123456789abcdef.vps").string());
    EXPECT_NE(a, b);
    EXPECT_TRUE(std::filesystem::is_directory(dir / "volpaint" / "sessions"));
}

}  // namespace
}  // namespace volpaint
