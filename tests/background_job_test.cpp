// The window's background jobs (trainer/window/background_job.h) with the real export they run: the
// outcome of work that finishes, fails or is cancelled, and a cancelled export that leaves no
// file, neither the one it was writing nor a temporary beside it.
#include "trainer/window/background_job.h"

#include <chrono>
#include <filesystem>
#include <thread>

#include <gtest/gtest.h>

#include "common/volume/phantom.h"
#include "common/volume/volume_io.h"
#include "tests/scratch_dir.h"
#include "tests/trained_engine.h"
#include "trainer/batch/export_source.h"
#include "trainer/batch/exports.h"

namespace volpaint {
namespace {

JobOutcome wait_for(BackgroundJob& job) {
    for (int i = 0; i < 60000; ++i) {
        if (auto outcome = job.poll()) return *outcome;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ADD_FAILURE() << "the job did not end within a minute";
    return {};
}

std::size_t files_in(const std::filesystem::path& dir) {
    return static_cast<std::size_t>(std::distance(std::filesystem::directory_iterator(dir),
                                                  std::filesystem::directory_iterator()));
}

TEST(BackgroundJob, FinishedWorkHandsItsResultToTheUiThread) {
    int on_ui = 0;
    BackgroundJob job("counting", [&](JobProgress& p) -> BackgroundJob::Result {
        for (int i = 0; i <= 10; ++i) p.report("step", i / 10.0);
        return {.message = "counted", .on_ui_thread = [&] { ++on_ui; }};
    });
    JobOutcome o = wait_for(job);
    EXPECT_EQ(o.kind, JobOutcome::Kind::Done);
    EXPECT_EQ(o.message, "counted");
    EXPECT_EQ(on_ui, 0) << "the UI thread runs it, not the worker";
    ASSERT_TRUE(o.on_ui_thread);
    o.on_ui_thread();
    EXPECT_EQ(on_ui, 1);
    EXPECT_DOUBLE_EQ(job.progress().fraction, 1.0);
}

TEST(BackgroundJob, AFailureBecomesAMessageNamingTheJob) {
    BackgroundJob job("opening scan.nii", [](JobProgress&) -> BackgroundJob::Result {
        throw std::runtime_error("scan.nii: truncated after 348 of 1000 bytes");
    });
    const JobOutcome o = wait_for(job);
    EXPECT_EQ(o.kind, JobOutcome::Kind::Failed);
    EXPECT_EQ(o.message, "opening scan.nii: scan.nii: truncated after 348 of 1000 bytes");
    EXPECT_FALSE(o.on_ui_thread);
}

TEST(BackgroundJob, ProgressClampsToZeroToOne) {
    JobProgress p;
    p.report("a", -3);
    EXPECT_EQ(p.snapshot().fraction, 0);
    p.report("b", 7);
    EXPECT_EQ(p.snapshot().fraction, 1);
    EXPECT_EQ(p.snapshot().step, "b");
}

// The export the window runs, cancelled while its first file is part written: the outcome says
// so, and the folder holds nothing, not even the temporary file the write went to.
TEST(BackgroundJob, ACancelledExportLeavesNoFile) {
    const auto dir = testing::scratch_dir();
    auto volume = std::make_shared<const Volume>(make_head_phantom(48, 3).volume);
    const ExportSource source = export_source(*test::trained_engine(volume));
    const auto path = (dir / "p.nii.gz").string();
    std::atomic<bool> saw_writing = false;
    BackgroundJob job("exporting", [&](JobProgress& p) -> BackgroundJob::Result {
        export_probabilities(source, path, [&](const std::string& file, double f) {
            if (f > 0.4) {  // past the classification: the file is being written
                saw_writing = true;
                p.cancel();
            }
            p.report(file, f);
        });
        return {.message = "exported"};
    });
    const JobOutcome o = wait_for(job);
    EXPECT_TRUE(saw_writing);
    EXPECT_EQ(o.kind, JobOutcome::Kind::Cancelled) << o.message;
    EXPECT_NE(o.message.find("cancelled"), std::string::npos) << o.message;
    EXPECT_EQ(files_in(dir), 0u);
}

// Dropping the job (the window closes) cancels it and waits: the work stops at its next report.
TEST(BackgroundJob, DestroyingARunningJobCancelsAndJoinsIt) {
    std::atomic<int> reports = 0;
    {
        BackgroundJob job("forever", [&](JobProgress& p) -> BackgroundJob::Result {
            for (;;) {
                p.report("spinning", 0.5);
                ++reports;
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
            }
        });
        while (reports < 3) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    const int after = reports;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_EQ(reports, after) << "the worker went on after its job was destroyed";
}

// The export's slab-by-slab classification is the engine's, voxel for voxel.
TEST(ExportSource, ClassifiesAsTheEngineDoesAndReportsEverySlab) {
    auto volume = std::make_shared<const Volume>(make_head_phantom(40, 5).volume);
    const auto engine = test::trained_engine(volume);
    const ExportSource source = export_source(*engine);
    std::vector<double> fractions;
    const auto p = classify_material(source, 0, [&](double f) { fractions.push_back(f); });
    EXPECT_EQ(p, engine->classify_volume(0));
    ASSERT_FALSE(fractions.empty());
    EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
    EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
}

}  // namespace
}  // namespace volpaint
