#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/session/session.h"
#include "tests/scratch_dir.h"
#include "tests/session_load_error.h"

namespace volpaint {
namespace {

Session sample_session() {
    Session s;
    s.volume_path = "head.nii.gz";
    s.volume_hash = "0123456789abcdef";
    s.dims = {16, 17, 18};
    s.spec = FeatureSpec::paper_scalar();
    s.training.hidden = 4;
    s.version = 42;
    WeightSet w;
    w.version = 41;
    w.inputs = 11;
    w.hidden = 4;
    for (int i = 0; i < 44; ++i) w.w1.push_back(0.01f * i - 0.2f);
    w.b1 = {0.1f, -0.2f, 0.3f, -0.4f};
    w.w2 = {1.5f, -2.5f, 0.5f, 3.0f};
    w.b2 = -0.75f;
    SessionMaterial brain;
    brain.style.name = "brain";
    brain.frozen = true;
    brain.strokes = {{2, {4, 5, 6}, 3, Paint::Material}, {0, {1, 2, 3}, 2.5, Paint::None}};
    brain.weights = w;
    SessionMaterial scalp;
    scalp.id = 1;
    scalp.style.name = "scalp";
    scalp.style.colour = {0.9f, 0.8f, 0.6f};
    scalp.style.opacity = 0.25f;
    scalp.strokes = {{1, {7, 8, 9}, 4, Paint::Background}};
    s.materials = {brain, scalp};
    return s;
}

TEST(Session, RoundTripsEverything) {
    const auto path = (testing::scratch_dir() / "s.volpaint").string();
    const Session s = sample_session();
    save_session(path, s);
    const Session back = load_session(path);
    EXPECT_EQ(back.volume_hash, s.volume_hash);
    EXPECT_EQ(back.dims, s.dims);
    EXPECT_EQ(back.spec, s.spec);
    EXPECT_EQ(back.training.hidden, 4);
    EXPECT_EQ(back.version, 42u);
    ASSERT_EQ(back.materials.size(), 2u);
    EXPECT_EQ(back.materials[0], s.materials[0]);
    EXPECT_EQ(back.materials[1], s.materials[1]);
}

TEST(Session, TruncatedCorruptOrForeignFilesAreRefusedAndThePreviousFileStays) {
    const auto dir = testing::scratch_dir();
    const auto path = (dir / "s.volpaint").string();
    save_session(path, sample_session());
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});

    const auto cut = (dir / "cut.volpaint").string();
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() - 9);
    EXPECT_NE(testing::session_load_error(cut).find("truncated"), std::string::npos)
        << testing::session_load_error(cut);

    std::string flipped = bytes;
    flipped[flipped.size() / 2] ^= 0x20;
    const auto bad = (dir / "bad.volpaint").string();
    std::ofstream(bad, std::ios::binary) << flipped;
    EXPECT_NE(testing::session_load_error(bad).find("CRC mismatch"), std::string::npos);

    const auto foreign = (dir / "foreign.volpaint").string();
    std::ofstream(foreign) << R"({"format": "something else"})";
    EXPECT_NE(testing::session_load_error(foreign).find("not a volpaint session file"),
              std::string::npos);
    EXPECT_NE(testing::session_load_error(foreign).find(foreign), std::string::npos);

    // A failed save (here: into a missing folder) leaves the previous session untouched.
    EXPECT_THROW(save_session((dir / "missing" / "s.volpaint").string(), sample_session()),
                 SessionError);
    EXPECT_EQ(load_session(path).version, 42u);
    for (const auto& entry : std::filesystem::directory_iterator(dir))
        EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos)
            << "stray temporary " << entry.path();
}

}  // namespace
}  // namespace volpaint
