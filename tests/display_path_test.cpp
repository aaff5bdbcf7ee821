// Paths as the trainer window's message line shows them (trainer/window/display_path.h).
#include "trainer/window/display_path.h"

#include <gtest/gtest.h>

namespace volpaint {
namespace {

TEST(DisplayPath, TheHomeFolderBecomesATilde) {
    EXPECT_EQ(display_path("/home/ann/scans/head.nii.gz", "/home/ann", 80), "~/scans/head.nii.gz");
    EXPECT_EQ(display_path("/home/ann", "/home/ann/", 80), "~");
    // Only a whole folder: /home/anna is not inside /home/ann.
    EXPECT_EQ(display_path("/home/anna/x.vps", "/home/ann", 80), "/home/anna/x.vps");
    EXPECT_EQ(display_path("/data/x.vps", "", 80), "/data/x.vps");
    EXPECT_EQ(display_path("/data/x.vps", "/", 80), "/data/x.vps");
}

TEST(DisplayPath, ALongPathLosesItsMiddleAndKeepsTheFileName) {
    const std::string path =
        "/home/ann/projects/study-2026/subjects/sub-0042/anat/sub-0042_T1w.nii.gz";
    const std::string shown = display_path(path, "/home/ann", 40);
    EXPECT_LE(shown.size(), 40u) << shown;
    EXPECT_EQ(shown.rfind("~/", 0), 0u) << shown;
    EXPECT_NE(shown.find("..."), std::string::npos) << shown;
    EXPECT_TRUE(shown.ends_with("/anat/sub-0042_T1w.nii.gz")) << shown;  // cut at a '/'
    EXPECT_EQ(shown, "~/projects/.../anat/sub-0042_T1w.nii.gz");
    EXPECT_EQ(display_path(path, "", 200), path);  // room enough: whole
}

TEST(DisplayPath, PathsInsideAMessageAreShortenedAndTheWordsKept) {
    EXPECT_EQ(shorten_paths("saved /home/ann/s.vps", "/home/ann", 80), "saved ~/s.vps");
    EXPECT_EQ(shorten_paths("token file '/home/ann/t': cannot open", "/home/ann", 80),
              "token file '~/t': cannot open");
    EXPECT_EQ(shorten_paths("/home/ann/m.nii.gz: no such file", "/home/ann", 80),
              "~/m.nii.gz: no such file");
    EXPECT_EQ(shorten_paths("no suggestion: nothing unsure", "/home/ann", 80),
              "no suggestion: nothing unsure");
    const std::string shown = shorten_paths(
        "saved /srv/lab/very/long/folder/names/that/go/on/and/on/session.vps now", "", 30);
    EXPECT_EQ(shown.rfind("saved /srv/", 0), 0u) << shown;
    EXPECT_NE(shown.find("session.vps now"), std::string::npos) << shown;
    EXPECT_LE(shown.size(), std::string("saved  now").size() + 30) << shown;
}

}  // namespace
}  // namespace volpaint
