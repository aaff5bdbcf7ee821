#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "common/session/session.h"
#include "common/volume/phantom.h"
#include "common/volume/segmentation_score.h"
#include "common/volume/volume_io.h"
#include "tests/scratch_dir.h"
#include "tests/volume_values.h"
#include "trainer/batch/headless.h"
#include "trainer/engine/engine.h"

namespace volpaint {
namespace {

// Strokes on the 48^3 head phantom's middle slices: brain inside, shell, skull and air outside.
std::string phantom_strokes(const std::string& task, bool brain_is_material) {
    const char* in = brain_is_material ? "material" : "background";
    const char* out = brain_is_material ? "background" : "material";
    std::string s = R"({"format": "volpaint-strokes/1", "task": ")" + task + R"(", "strokes": [)";
    bool first = true;
    auto add = [&](int axis, int x, int y, int z, int r, const char* paint) {
        s += (first ? "" : ", ") + std::string("{\"axis\": ") + std::to_string(axis) +
             ", \"center\": [" + std::to_string(x) + ", " + std::to_string(y) + ", " +
             std::to_string(z) + "], \"radius\": " + std::to_string(r) + ", \"paint\": \"" + paint +
             "\"}";
        first = false;
    };
    for (int axis = 0; axis < 3; ++axis) {
        add(axis, 24, 24, 24, 6, in);
        add(axis, axis == 0 ? 24 : 4, axis == 0 ? 4 : 24, 24, 2, out);    // air / scalp
        add(axis, axis == 0 ? 24 : 44, axis == 0 ? 44 : 24, 24, 2, out);  // the other side
        add(axis, axis == 0 ? 24 : 8, 24, axis == 0 ? 8 : 24, 2, out);    // shell
        add(axis, axis == 0 ? 24 : 40, 24, axis == 0 ? 40 : 24, 2, out);
    }
    return s + "]}";
}

TEST(Headless, TrainsExportsAndBuildsTwoMaterials) {
    const auto dir = testing::scratch_dir();
    const Phantom p = make_head_phantom(48, 11);
    write_nifti((dir / "head.nii.gz").string(), p.volume);
    write_nifti((dir / "brain.nii.gz").string(), p.truth);
    std::ofstream(dir / "brain.json") << phantom_strokes("brain", true);
    std::ofstream(dir / "rest.json") << phantom_strokes("rest", false);

    HeadlessOptions o;
    o.volume = (dir / "head.nii.gz").string();
    o.strokes = {(dir / "brain.json").string(), (dir / "rest.json").string()};
    o.train_seconds = 0.6;
    o.ground_truth = (dir / "brain.nii.gz").string();
    o.error_csv = (dir / "out" / "error.csv").string();
    o.export_probability = (dir / "out" / "p.nii.gz").string();
    o.export_labels = (dir / "out" / "labels.nii.gz").string();
    o.export_slices = (dir / "out" / "slices").string();
    int published = 0;
    const auto engine = run_headless(o, [&published](const Engine&) { ++published; });

    ASSERT_EQ(engine->materials().size(), 2u);
    EXPECT_TRUE(engine->materials()[0].frozen);
    EXPECT_EQ(engine->materials()[1].style.name, "rest");
    EXPECT_GT(published, 4);
    const Volume brain_p = load_volume(o.export_probability);
    const SegmentationScore score = score_segmentation(test::values_of(brain_p), p.truth);
    EXPECT_GT(score.dice, 0.65) << "brain Dice " << score.dice;
    EXPECT_TRUE(std::filesystem::exists(dir / "out" / "p-rest.nii.gz"));
    const LabelVolume labels = load_mask(o.export_labels);
    EXPECT_GT(labels.count_nonzero(), p.truth.count_nonzero());
    std::ifstream csv(o.error_csv);
    std::string header, row;
    std::getline(csv, header);
    EXPECT_EQ(header, "material,seconds,steps,loss,sample_error,dice,balanced_error");
    int rows = 0;
    while (std::getline(csv, row)) ++rows;
    EXPECT_GE(rows, 8);  // two materials, every 0.1 s of 0.6 s
    int pngs = 0;
    for (const auto& f : std::filesystem::directory_iterator(dir / "out" / "slices"))
        pngs += f.path().extension() == ".png";
    EXPECT_EQ(pngs, 6);
}

TEST(Headless, BadInputsNameTheFile) {
    HeadlessOptions o;
    o.volume = "missing.nii.gz";
    o.strokes = {"x.json"};
    EXPECT_THROW(run_headless(o, nullptr), std::exception);
    const auto dir = testing::scratch_dir();
    write_nifti((dir / "head.nii.gz").string(), make_head_phantom(16, 1).volume);
    std::ofstream(dir / "bad.json") << R"({"format": "volpaint-strokes/9", "strokes": []})";
    o.volume = (dir / "head.nii.gz").string();
    o.strokes = {(dir / "bad.json").string()};
    try {
        run_headless(o, nullptr);
        FAIL() << "a foreign stroke format was accepted";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
    }
}

// Runs the real volpaint-trainer with `args`; returns its exit status and, in `output`, its
// stdout and stderr together.
int run_trainer(const std::string& args, std::string& output) {
    const std::string command = std::string(VOLPAINT_TRAINER_BIN) + " --headless " + args + " 2>&1";
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return -1;
    char buffer[4096];
    while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe))
        output.append(buffer, n);
    const int status = pclose(pipe);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string one_stroke_file(const std::string& task, const std::string& strokes) {
    return R"({"format": "volpaint-strokes/1", "task": ")" + task + R"(", "strokes": [)" + strokes +
           "]}";
}

// Runs the real trainer for 0.3 s on a head phantom of `size`^3 with one stroke file, both
// written to this test's scratch folder; returns the exit status, the output in `out`.
int run_trainer_on_phantom(int size, std::uint64_t seed, const std::string& strokes_name,
                           const std::string& strokes_json, const std::string& extra_args,
                           std::string& out) {
    const auto dir = testing::scratch_dir();
    write_nifti((dir / "head.nii.gz").string(), make_head_phantom(size, seed).volume);
    std::ofstream(dir / strokes_name) << strokes_json;
    return run_trainer("--volume " + (dir / "head.nii.gz").string() + " --strokes " +
                           (dir / strokes_name).string() + " --train-seconds 0.3" + extra_args,
                       out);
}

// A run that failed and said why.
void expect_failed_saying(int rc, const std::string& out, const std::string& reason) {
    EXPECT_NE(rc, 0) << out;
    EXPECT_NE(out.find(reason), std::string::npos) << out;
}

// The volume as the one plain argument (a file manager's "open with"): the same as --volume.
TEST(Headless, APlainArgumentIsTheVolume) {
    const auto dir = testing::scratch_dir();
    std::string out;
    const std::string missing = (dir / "no_such_scan.nii.gz").string();
    expect_failed_saying(run_trainer(missing + " --train-seconds 0.1", out), out, "no_such_scan");
    write_nifti((dir / "head.nii.gz").string(), make_head_phantom(24, 3).volume);
    std::ofstream(dir / "brain.json")
        << one_stroke_file("brain",
                           R"({"axis": 2, "center": [12, 12, 12], "radius": 3, "paint": "material"},
           {"axis": 2, "center": [2, 2, 12], "radius": 2, "paint": "background"})");
    out.clear();
    const int rc = run_trainer((dir / "head.nii.gz").string() + " --strokes " +
                                   (dir / "brain.json").string() + " --train-seconds 0.2",
                               out);
    EXPECT_EQ(rc, 0) << out;
}

// The memory budget for volumes read in pieces is said at start, given or by default.
TEST(Headless, PrintsItsMemoryBudget) {
    const std::string strokes = one_stroke_file(
        "brain", R"({"axis": 2, "center": [12, 12, 12], "radius": 3, "paint": "material"},
           {"axis": 2, "center": [2, 2, 12], "radius": 2, "paint": "background"})");
    std::string out;
    EXPECT_EQ(run_trainer_on_phantom(24, 3, "brain.json", strokes, " --memory-budget 64MiB", out),
              0)
        << out;
    EXPECT_NE(out.find("memory budget: 64 MiB (--memory-budget)"), std::string::npos) << out;
    out.clear();
    EXPECT_EQ(run_trainer_on_phantom(24, 3, "brain.json", strokes, "", out), 0) << out;
    EXPECT_NE(out.find(" MiB (default)"), std::string::npos) << out;
}

// The trainer's own command line: a mistyped flag names the nearest ones and fails before any
// work; --help lists the user's groups apart from the test-only flags.
TEST(Headless, ATyposFlagNamesTheNearestAndHelpIsGrouped) {
    std::string out;
    expect_failed_saying(run_trainer("--strokez a.json", out), out,
                         "unknown flag --strokez; did you mean --strokes?");
    out.clear();
    expect_failed_saying(run_trainer("--hidden many", out), out, "--hidden");
    out.clear();  // alone it would be ignored, and the user would look for a file never written
    expect_failed_saying(run_trainer("--output x.xml", out), out,
                         "--output requires --convert-to-bdv");
    out.clear();
    ASSERT_EQ(run_trainer("--help", out), 0) << out;
    EXPECT_EQ(out.rfind("Usage: volpaint-trainer [FILE] [options]\n", 0), 0u) << out;
    const std::size_t serving = out.find("\nServing:\n"),
                      testing = out.find("\nTesting and benchmarks:\n");
    ASSERT_NE(serving, std::string::npos) << out;
    ASSERT_NE(testing, std::string::npos) << out;
    EXPECT_GT(out.find("--debug-frame-sleep-ms", testing), testing) << out;
    EXPECT_LT(out.find("--listen ADDR:PORT"), testing) << out;
    EXPECT_NE(out.find("(default: 127.0.0.1:47800)"), std::string::npos) << out;
}

// The phantom painted with one material disk and nothing else, trained with `flags`.
int run_material_paint_only(const std::string& flags, std::string& out) {
    return run_trainer_on_phantom(
        24, 2, "only.json",
        one_stroke_file("tumour",
                        R"({"axis": 2, "center": [12, 12, 12], "radius": 3, "paint": "material"})"),
        flags, out);
}

// Painting only material cannot train: the run fails, naming the material and the reason.
// Without the background prior, material paint alone has nothing to tell it from.
TEST(Headless, AMaterialThatCannotTrainFailsTheRunNamingIt) {
    std::string out;
    const int rc = run_material_paint_only(" --background-prior-margin -1", out);
    expect_failed_saying(rc, out, "material 'tumour' could not be trained: no background samples");
}

// With it (the default), the voxels far from the painted values are the background.
TEST(Headless, MaterialPaintAloneTrainsOnTheBackgroundPrior) {
    std::string out;
    const int rc = run_material_paint_only("", out);
    EXPECT_EQ(rc, 0) << out;
    EXPECT_EQ(out.find("could not be trained"), std::string::npos) << out;
}

// An absurd radius (10 000) would paint whole slices and make training diverge; it is refused
// when the file is read, naming the file, the stroke and the limit.
TEST(Headless, AnAbsurdRadiusIsRefusedNamingTheLimit) {
    std::string out;
    const int rc = run_trainer_on_phantom(
        24, 2, "huge.json",
        one_stroke_file("brain",
                        R"({"axis": 2, "center": [12, 12, 12], "radius": 3, "paint": "background"},
                    {"axis": 2, "center": [12, 12, 13], "radius": 10000, "paint": "material"})"),
        "", out);
    expect_failed_saying(rc, out, "huge.json': stroke 1: radius 10000 exceeds the limit 24");
    EXPECT_EQ(out.find("training:"), std::string::npos) << "trained anyway: " << out;
}

// A run whose training diverges repeatedly prints the reason and exits non-zero. The
// trainer calls it that once the step has shrunk below 1e-7; a learning rate below that floor
// reaches the same state from the first step, without waiting for real explosions.
TEST(Headless, RepeatedDivergenceFailsTheRun) {
    std::string out;
    const int rc = run_trainer_on_phantom(48, 11, "brain.json", phantom_strokes("brain", true),
                                          " --learning-rate 1e-9", out);
    expect_failed_saying(rc, out,
                         "material 'brain' could not be trained: training diverged repeatedly");
}

TEST(Engine, PaintRefusesAnAbsurdRadiusAndChangesNothing) {
    auto volume = std::make_shared<const Volume>(make_head_phantom(16, 1).volume);
    Engine engine(volume, FeatureSpec::paper_scalar(), TrainingOptions{});
    EXPECT_EQ(max_stroke_radius(volume->dims()), 16);
    engine.paint({2, {8, 8, 8}, 16, Paint::Material});  // the limit itself is allowed
    const std::vector<Stroke> drag = {{2, {8, 8, 9}, 2, Paint::Background},
                                      {2, {8, 8, 9}, 1e4, Paint::Background}};
    try {
        engine.paint(drag, false);
        FAIL() << "a radius of 10 000 was painted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("exceeds the limit 16"), std::string::npos)
            << e.what();
    }
    EXPECT_EQ(engine.live().strokes().size(), 1u);
    EXPECT_EQ(engine.live().paint.count(Paint::Background), 0);
    EXPECT_THROW(engine.paint({2, {8, 8, 8}, -1, Paint::Material}), std::invalid_argument);
}

// A session restored and the same --strokes file given again must not paint every stroke
// twice: strokes the live material holds already are skipped.
TEST(Engine, RestoredSessionDoesNotPaintTheSameStrokesTwice) {
    auto volume = std::make_shared<const Volume>(make_head_phantom(16, 1).volume);
    const std::vector<Stroke> file = {{2, {8, 8, 8}, 3, Paint::Material},
                                      {2, {2, 2, 8}, 1, Paint::Background}};
    Engine engine(volume, FeatureSpec::paper_scalar(), TrainingOptions{});
    EXPECT_EQ(engine.paint_new(file), 0u);
    const auto path = (testing::scratch_dir() / "s.vps").string();
    save_session(path, engine.to_session("phantom", "hash"));
    const auto restored = Engine::restore(volume, load_session(path));
    EXPECT_EQ(restored->paint_new(file), 2u);
    EXPECT_EQ(restored->live().strokes().size(), 2u);
    std::vector<Stroke> more = file;
    more.push_back({2, {12, 12, 8}, 1, Paint::Background});  // an edited file: only the new one
    EXPECT_EQ(restored->paint_new(more), 2u);
    EXPECT_EQ(restored->live().strokes().size(), 3u);
    ASSERT_TRUE(restored->undo());  // each painted stroke is its own action, as before
    EXPECT_EQ(restored->live().strokes().size(), 2u);
}

// The Dice of each "corrective round R (...): ... Dice D" line of a trainer's output, in order.
std::vector<double> round_dice(const std::string& out) {
    std::vector<double> dice;
    for (std::size_t at = out.find("corrective round "); at != std::string::npos;
         at = out.find("corrective round ", at + 1)) {
        const std::size_t d = out.find("Dice ", at), end = out.find('\n', at);
        if (d != std::string::npos && d < end) dice.push_back(std::stod(out.substr(d + 5)));
    }
    return dice;
}

// The corrective loop: two rounds of either simulated user on the 48^3
// head phantom must not lower the Dice they started from. The strokes paint the brain and the
// air on one slice only, so the network first takes the shell for brain (Dice about 0.63) and
// the users have errors to correct (about 0.8 after two rounds).
TEST(Headless, SimulatedCorrectiveRoundsDoNotLowerDice) {
    const auto dir = testing::scratch_dir();
    const Phantom p = make_head_phantom(48, 11);
    write_nifti((dir / "head.nii.gz").string(), p.volume);
    write_nifti((dir / "brain.nii.gz").string(), p.truth);
    const auto disk = [](int x, int y, int r, const char* paint) {
        return "{\"axis\": 2, \"center\": [" + std::to_string(x) + ", " + std::to_string(y) +
               ", 24], \"radius\": " + std::to_string(r) + ", \"paint\": \"" + paint + "\"}";
    };
    std::ofstream(dir / "brain.json") << one_stroke_file(
        "brain", disk(24, 24, 6, "material") + ", " + disk(4, 24, 2, "background") + ", " +
                     disk(44, 24, 2, "background") + ", " + disk(24, 4, 2, "background") + ", " +
                     disk(24, 44, 2, "background"));
    for (const std::string user : {"errors", "suggestions"}) {
        std::string out;
        const int rc = run_trainer("--volume " + (dir / "head.nii.gz").string() + " --strokes " +
                                       (dir / "brain.json").string() + " --ground-truth " +
                                       (dir / "brain.nii.gz").string() +
                                       " --train-seconds 0.5 --simulate-rounds 2 --round-seconds "
                                       "0.5 --simulate-user " +
                                       user,
                                   out);
        ASSERT_EQ(rc, 0) << out;
        const std::vector<double> dice = round_dice(out);
        ASSERT_EQ(dice.size(), 3u) << out;
        EXPECT_GE(dice.back(), dice.front()) << user << ":\n" << out;
        EXPECT_NE(out.find("corrective round 2 (" + user + "): "), std::string::npos) << out;
    }
}

TEST(Headless, SimulatedRoundsRefuseAMissingOrMisfitMaskNamingIt) {
    const auto dir = testing::scratch_dir();
    write_nifti((dir / "head.nii.gz").string(), make_head_phantom(48, 11).volume);
    write_nifti((dir / "small.nii.gz").string(), make_head_phantom(24, 11).truth);
    std::ofstream(dir / "brain.json") << phantom_strokes("brain", true);
    const std::string common = "--volume " + (dir / "head.nii.gz").string() + " --strokes " +
                               (dir / "brain.json").string() + " --simulate-rounds 1";
    std::string out;
    EXPECT_NE(run_trainer(common + " --ground-truth " + (dir / "small.nii.gz").string(), out), 0);
    EXPECT_NE(out.find("small.nii.gz: ground truth grid 24x24x24 differs from the volume's "
                       "48x48x48"),
              std::string::npos)
        << out;
    out.clear();
    EXPECT_NE(run_trainer(common + " --ground-truth " + (dir / "gone.nii.gz").string(), out), 0);
    EXPECT_NE(out.find("gone.nii.gz"), std::string::npos) << out;
    out.clear();
    EXPECT_NE(run_trainer(common, out), 0);
    EXPECT_NE(out.find("--simulate-rounds needs --ground-truth MASK"), std::string::npos) << out;
    out.clear();
    EXPECT_NE(run_trainer(common + " --ground-truth " + (dir / "small.nii.gz").string() +
                              " --simulate-user oracle",
                          out),
              0);
    EXPECT_NE(out.find("--simulate-user: oracle not in {errors,suggestions}"), std::string::npos)
        << out;
}

}  // namespace
}  // namespace volpaint

namespace volpaint {
namespace {

// A previous segmentation as the paint: the run trains from it alone and scores well
// against the very region it was painted from, and a mask on another grid is refused by name.
TEST(Headless, PaintsFromAMaskAndTrainsFromItAlone) {
    const auto dir = testing::scratch_dir();
    const Phantom p = make_head_phantom(48, 4);
    write_nifti((dir / "head.nii.gz").string(), p.volume);
    write_nifti((dir / "brain.nii.gz").string(), p.truth);
    std::string out;
    const int rc = run_trainer("--volume " + (dir / "head.nii.gz").string() + " --paint-from " +
                                   (dir / "brain.nii.gz").string() + " --ground-truth " +
                                   (dir / "brain.nii.gz").string() + " --train-seconds 1",
                               out);
    ASSERT_EQ(rc, 0) << out;
    EXPECT_NE(out.find("not-material disks from the region"), std::string::npos) << out;
    const auto at = out.rfind("Dice ");
    ASSERT_NE(at, std::string::npos) << out;
    EXPECT_GT(std::stod(out.substr(at + 5)), 0.7) << out;  // 0.80 here; the shell is a decoy
    write_nifti((dir / "small.nii.gz").string(), make_head_phantom(24, 4).truth);
    std::string refused;
    EXPECT_NE(run_trainer("--volume " + (dir / "head.nii.gz").string() + " --paint-from " +
                              (dir / "small.nii.gz").string(),
                          refused),
              0);
    EXPECT_NE(refused.find("small.nii.gz"), std::string::npos) << refused;
    EXPECT_NE(refused.find("differs"), std::string::npos) << refused;
}

}  // namespace
}  // namespace volpaint
