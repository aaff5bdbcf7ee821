// Opening a volume with its session (trainer/engine/volume_session.h), as the command line and
// the File menu both do: a new session, the same one restored, and a session of another volume
// refused naming the file and both hashes.
#include "trainer/engine/volume_session.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/volume/phantom.h"
#include "tests/scratch_dir.h"

namespace volpaint {
namespace {

VolumeSessionRequest request(const std::string& volume, const std::string& session) {
    return {.volume_path = volume,
            .session_path = session,
            .load = {},
            .spec_for = [](const Volume&) { return FeatureSpec::paper_scalar(); },
            .training = {}};
}

TEST(VolumeSession, NewThenRestoredThenRefusedForAnotherVolume) {
    const auto dir = testing::scratch_dir();
    const std::string head = (dir / "head.nii.gz").string(),
                      other = (dir / "other.nii.gz").string();
    const std::string session = (dir / "head.vps").string();
    write_nifti(head, make_head_phantom(16, 1).volume);
    write_nifti(other, make_head_phantom(16, 2).volume);

    std::vector<double> steps;
    OpenedVolume fresh =
        open_volume_session(request(head, session),
                            [&steps](const std::string&, double done) { steps.push_back(done); });
    EXPECT_FALSE(fresh.restored);
    EXPECT_EQ(fresh.session_path, session);
    EXPECT_EQ(steps.back(), 1.0);
    save_session(session, fresh.engine->to_session(head, fresh.hash));

    const OpenedVolume again = open_volume_session(request(head, session));
    EXPECT_TRUE(again.restored);
    EXPECT_EQ(again.hash, fresh.hash);

    try {
        open_volume_session(request(other, session));
        FAIL() << "a session of another volume was restored";
    } catch (const std::exception& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(session + ": a session of another volume"), std::string::npos) << what;
        EXPECT_NE(what.find(fresh.hash), std::string::npos) << what;
        EXPECT_NE(what.find(other), std::string::npos) << what;
    }
    EXPECT_THROW(open_volume_session(request((dir / "none.nii.gz").string(), session)),
                 std::exception);
}

}  // namespace
}  // namespace volpaint
