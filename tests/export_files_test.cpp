// The window's export to a base name (trainer/batch/export_files.h), on real files in a scratch
// folder: which of its files exist already, and which files of an earlier export to the same
// base it removes (ours only).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "scratch_dir.h"
#include "trainer/batch/export_files.h"

namespace volpaint {
namespace {

namespace fs = std::filesystem;

void touch(const fs::path& path) {
    fs::create_directories(path.parent_path());
    std::ofstream(path) << "x";
}

ExportSource trained(std::initializer_list<const char*> names) {
    ExportSource s;
    for (const char* n : names) {
        ExportMaterial m;
        m.style.name = n;
        m.weights = std::make_shared<const WeightSet>();
        s.materials.push_back(m);
    }
    return s;
}

TEST(ExportFiles, NamesEveryFileTheExportWrites) {
    const ExportFiles f =
        export_files("out/ch2", trained({"brain", "scalp"}), {"brain_axis0_90.png"});
    const std::vector<std::string> expected = {
        "out/ch2-slices/brain_axis0_90.png", "out/ch2-probability.nii.gz",
        "out/ch2-probability-scalp.nii.gz",  "out/ch2-labels.nii.gz",
        "out/ch2-labels_itksnap.txt",        "out/ch2-labels_slicer.ctbl"};
    EXPECT_EQ(f.files, expected);
    EXPECT_EQ(slice_image_name("brain", 2, 88), "brain_axis2_88.png");
    EXPECT_TRUE(is_slice_image_name("white matter_axis1_0.png"));
    EXPECT_FALSE(is_slice_image_name("brain_axis3_88.png"));
    EXPECT_FALSE(is_slice_image_name("brain_axis2_88b.png"));
    EXPECT_FALSE(is_slice_image_name("photo.png"));
    EXPECT_FALSE(is_slice_image_name("_axis0_1.png"));
}

TEST(ExportFiles, AChosenFileOfAnEarlierExportStandsForItsBase) {
    EXPECT_EQ(export_base("/d/ch2"), "/d/ch2");
    EXPECT_EQ(export_base("/d/ch2.nii.gz"), "/d/ch2");
    EXPECT_EQ(export_base("/d/ch2-"), "/d/ch2");  // the chooser's completion of "ch2"
    EXPECT_EQ(export_base("/d/ch2-probability.nii.gz"), "/d/ch2");
    EXPECT_EQ(export_base("/d/ch2-labels.nii"), "/d/ch2");
    EXPECT_EQ(export_base("/d/ch2-labels_itksnap.txt"), "/d/ch2");
    EXPECT_EQ(export_base("/d/ch2-labels_slicer.ctbl"), "/d/ch2");
    EXPECT_EQ(export_base("/d/my-labels-v2"), "/d/my-labels-v2");
}

TEST(ExportFiles, FindsWhichFilesWouldBeOverwritten) {
    const fs::path dir = testing::scratch_dir();
    const std::string base = (dir / "ch2").string();
    const ExportFiles f = export_files(base, trained({"brain"}), {"brain_axis2_90.png"});
    EXPECT_TRUE(existing_files(f).empty());
    touch(dir / "ch2-labels.nii.gz");
    touch(dir / "ch2-slices" / "brain_axis2_90.png");
    touch(dir / "other-labels.nii.gz");  // another base: not this export's
    const std::vector<std::string> expected = {(dir / "ch2-slices" / "brain_axis2_90.png").string(),
                                               (dir / "ch2-labels.nii.gz").string()};
    EXPECT_EQ(existing_files(f), expected);
}

TEST(ExportFiles, RemovesAnEarlierExportsStaleFilesOnly) {
    const fs::path dir = testing::scratch_dir();
    const std::string base = (dir / "ch2").string();
    // An earlier export with three materials, slices elsewhere; the user's own files beside it.
    for (const char* f :
         {"ch2-probability.nii.gz", "ch2-probability-scalp.nii.gz", "ch2-probability-skull.nii.gz",
          "ch2-labels.nii.gz", "ch2-slices/brain_axis2_90.png", "ch2-slices/scalp_axis2_90.png",
          "ch2-slices/brain_axis2_70.png", "ch2-slices/notes.txt", "ch2-slices/photo.png",
          "ch2-probability-scalp.nii.gz.bak", "mine-probability-scalp.nii.gz", "ch2.nii.gz"})
        touch(dir / f);
    const ExportFiles f = export_files(base, trained({"brain", "scalp"}),
                                       {"brain_axis2_90.png", "scalp_axis2_90.png"});
    const std::vector<std::string> expected = {(dir / "ch2-probability-skull.nii.gz").string(),
                                               (dir / "ch2-slices/brain_axis2_70.png").string()};
    EXPECT_EQ(stale_files(f), expected);
    EXPECT_EQ(remove_stale_files(f), 2u);
    EXPECT_FALSE(fs::exists(dir / "ch2-probability-skull.nii.gz"));
    EXPECT_FALSE(fs::exists(dir / "ch2-slices/brain_axis2_70.png"));
    for (const char* kept :
         {"ch2-probability-scalp.nii.gz", "ch2-slices/scalp_axis2_90.png", "ch2-slices/notes.txt",
          "ch2-slices/photo.png", "ch2-probability-scalp.nii.gz.bak",
          "mine-probability-scalp.nii.gz", "ch2.nii.gz"})
        EXPECT_TRUE(fs::exists(dir / kept)) << kept;
    EXPECT_TRUE(stale_files(f).empty());
}

TEST(ExportFiles, NoEarlierExportLeavesNothingStale) {
    const fs::path dir = testing::scratch_dir();
    const ExportFiles f = export_files((dir / "new").string(), trained({"brain"}), {});
    EXPECT_TRUE(stale_files(f).empty());  // the slices folder does not exist yet
    EXPECT_EQ(remove_stale_files(f), 0u);
}

}  // namespace
}  // namespace volpaint
