// File > Open recent (trainer/window/recent_volumes.h): newest first, no duplicates, at most ten,
// kept across runs, gone files hidden, and a damaged list never stops the window.
#include "trainer/window/recent_volumes.h"

#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/scratch_dir.h"

namespace volpaint {
namespace {

std::string touch(const std::filesystem::path& path) {
    std::ofstream(path) << "x";
    return path.string();
}

TEST(RecentVolumes, NewestFirstWithoutDuplicatesAndKeptAcrossRuns) {
    const auto dir = testing::scratch_dir();
    const auto a = touch(dir / "a.nii.gz"), b = touch(dir / "b.nii.gz");
    {
        RecentVolumes recent(dir / "recent.json");
        EXPECT_TRUE(recent.add(a));
        EXPECT_TRUE(recent.add(b));
        EXPECT_TRUE(recent.add(a));
    }
    const RecentVolumes again(dir / "recent.json");
    EXPECT_EQ(again.existing(), (std::vector<std::string>{a, b}));
    EXPECT_EQ(again.load_error(), "");
}

TEST(RecentVolumes, KeepsTenAndHidesFilesThatAreGone) {
    const auto dir = testing::scratch_dir();
    RecentVolumes recent(dir / "recent.json");
    for (int i = 0; i < 12; ++i) {
        char name[16];  // GCC 12 warns (-Wrestrict, wrongly) on "v" + std::to_string(i)
        std::snprintf(name, sizeof name, "v%d.nii", i);
        recent.add(touch(dir / name));
    }
    ASSERT_EQ(recent.all().size(), RecentVolumes::kMax);
    EXPECT_EQ(recent.all().front(), (dir / "v11.nii").string());
    EXPECT_EQ(recent.all().back(), (dir / "v2.nii").string());
    std::filesystem::remove(dir / "v5.nii");
    EXPECT_EQ(recent.existing().size(), RecentVolumes::kMax - 1);
    EXPECT_EQ(recent.all().size(), RecentVolumes::kMax) << "a share may be back tomorrow";
}

TEST(RecentVolumes, RelativePathsAreStoredAbsolute) {
    const auto dir = testing::scratch_dir();
    RecentVolumes recent(dir / "recent.json");
    recent.add("some/where/../scan.nii");
    EXPECT_EQ(recent.all().front(),
              (std::filesystem::current_path() / "some/scan.nii").lexically_normal().string());
}

TEST(RecentVolumes, ADamagedListIsReportedAndStartsAgain) {
    const auto dir = testing::scratch_dir();
    std::ofstream(dir / "recent.json") << "{\"format\": \"volpaint-recent/1\", \"volumes\": [1,";
    RecentVolumes recent(dir / "recent.json");
    EXPECT_TRUE(recent.all().empty());
    EXPECT_NE(recent.load_error().find("recent.json"), std::string::npos) << recent.load_error();
    EXPECT_TRUE(recent.add(touch(dir / "a.nii")));  // and the next add writes a good one
    EXPECT_EQ(RecentVolumes(dir / "recent.json").all().size(), 1u);
}

TEST(RecentVolumes, AnUnwritableListSaysWhyAndStillChangesInMemory) {
    const auto dir = testing::scratch_dir();
    touch(dir / "file");
    RecentVolumes recent(dir / "file" / "recent.json");  // its folder is a file
    EXPECT_FALSE(recent.add(touch(dir / "a.nii")));
    EXPECT_FALSE(recent.write_error().empty());
    EXPECT_EQ(recent.all().size(), 1u);
}

}  // namespace
}  // namespace volpaint
