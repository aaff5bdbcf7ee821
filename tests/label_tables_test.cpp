// Label descriptions for ITK-SNAP and 3D Slicer (trainer/batch/label_tables.h): one line per
// material at its label value, its colour in 0..255, names kept readable by each format's rules.
#include <gtest/gtest.h>

#include "trainer/batch/label_tables.h"

namespace volpaint {
namespace {

const std::vector<LabelEntry> kLabels = {{1, "white matter", {1.0f, 0.5f, 0.0f}},
                                         {2, "the \"grey\" one", {0.0f, 0.0f, 1.0f}}};

TEST(LabelTables, ItkSnapQuotesEachNameAtItsValue) {
    const std::string text = itksnap_label_description(kLabels);
    EXPECT_NE(text.find("    0     0    0    0        0  0  0    \"Clear Label\"\n"),
              std::string::npos);
    EXPECT_NE(text.find("    1   255  128    0        1  1  1    \"white matter\"\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("\"the 'grey' one\""), std::string::npos) << text;  // no stray quote
}

TEST(LabelTables, SlicerNamesAreOneWordEach) {
    const std::string text = slicer_colour_table(kLabels);
    EXPECT_NE(text.find("\n0 background 0 0 0 0\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\n1 white_matter 255 128 0 255\n"), std::string::npos) << text;
    EXPECT_NE(text.find("\n2 the_\"grey\"_one 0 0 255 255\n"), std::string::npos) << text;
}

TEST(LabelTables, BothTablesStateTheOverlapRule) {
    const std::vector<LabelEntry> labels = {{1, "brain", {1, 1, 1}}, {2, "thalamus", {1, 0, 0}}};
    const std::string rule = std::string("# ") + kLabelOrderRule + "\n";
    EXPECT_NE(itksnap_label_description(labels).find(rule), std::string::npos);
    EXPECT_NE(slicer_colour_table(labels).find(rule), std::string::npos);
}

}  // namespace
}  // namespace volpaint
