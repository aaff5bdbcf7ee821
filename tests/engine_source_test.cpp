// The engine on a volume read in pieces (over the memory budget): its painted samples and
// classified slices equal those of the same voxels held whole, bit for bit; its overview is a
// coarser level; the slicers' planes show the overview's at once and level 0's once read; a read
// that fails is said once, naming the file; renderers get its pyramid brick by brick.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "common/classify/slice_geometry.h"
#include "common/volume/bdv_writer.h"
#include "common/volume/in_memory_source.h"
#include "common/volume/open_source.h"
#include "common/volume/phantom.h"
#include "common/volume/pyramid.h"
#include "common/volume/volume_hash.h"
#include "common/volume/volume_io.h"
#include "common/volume/volume_window.h"
#include "protocol/remote_source.h"
#include "tests/protocol_test_support.h"
#include "tests/scratch_dir.h"
#include "tests/trained_engine.h"
#include "trainer/batch/apply_classifier.h"
#include "trainer/batch/headless.h"
#include "trainer/engine/engine.h"
#include "trainer/engine/slice_plane.h"
#include "trainer/engine/weight_server.h"
#include "trainer/window/plane_loader.h"

namespace volpaint {
namespace {

using namespace std::chrono_literals;

// An 80^3 head as BigDataViewer writes it (a pyramid of 80, 40, 20, 10), opened as a source, and
// the same voxels held whole.
struct HeadFiles {
    std::shared_ptr<const VoxelSource> source;
    std::shared_ptr<const Volume> held;
    std::string xml;
};

HeadFiles head_files() {
    HeadFiles h;
    const auto phantom = std::make_shared<const Volume>(make_head_phantom(80, 5).volume);
    h.xml = (testing::scratch_dir() / "head.xml").string();
    BdvWriteOptions o;
    o.chunk = 32;
    o.max_levels = 4;
    write_bdv(InMemorySource(phantom), h.xml, {}, o);
    h.source = open_source(h.xml);
    h.held = std::make_shared<const Volume>(read_level(*h.source, 0));
    return h;
}

// Overviews of at most 20^3 uint16 voxels: the 20^3 level.
constexpr std::uint64_t kSmallOverview = 20 * 20 * 20 * 2;

EngineVolume streamed(const HeadFiles& h) {
    return EngineVolume(h.source, std::uint64_t(1) << 20, kSmallOverview);
}

std::vector<Stroke> strokes_on_three_axes() {
    return {Stroke{.axis = 2, .center = {40, 40, 40}, .radius = 6, .paint = Paint::Material},
            Stroke{.axis = 0, .center = {33, 50, 20}, .radius = 4, .paint = Paint::Material},
            Stroke{.axis = 1, .center = {10, 5, 70}, .radius = 5, .paint = Paint::Background},
            Stroke{.axis = 2, .center = {79, 0, 0}, .radius = 3, .paint = Paint::Background}};
}

void expect_same_samples(const SampleSet& a, const SampleSet& b) {
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.labels, b.labels);
    EXPECT_EQ(a.groups, b.groups);
    EXPECT_TRUE(a.features == b.features);
}

TEST(EngineSource, TheOverviewIsTheFinestLevelWithinItsBytes) {
    const HeadFiles h = head_files();
    const EngineVolume v = streamed(h);
    EXPECT_FALSE(v.held());
    EXPECT_EQ(v.overview().dims(), (Dims{20, 20, 20}));
    EXPECT_EQ(v.overview_factor(), (std::array<int, 3>{4, 4, 4}));
    const Volume level2 = read_level(*h.source, 2);
    EXPECT_TRUE(std::ranges::equal(v.overview().stored(), level2.stored()));
    EXPECT_THROW((void)v.volume(), std::logic_error);
    // One level only: sampled instead.
    const EngineVolume one(std::make_shared<InMemorySource>(h.held), 1 << 20, kSmallOverview);
    EXPECT_LE(one.overview().memory_bytes(), kSmallOverview);
    EXPECT_GT(one.overview_factor()[0], 1);
    const int f = one.overview_factor()[0];
    EXPECT_EQ(one.overview().at(1, 2, 3), h.held->at(f + f / 2, 2 * f + f / 2, 3 * f + f / 2));
}

TEST(EngineSource, PaintedSamplesEqualTheHeldVolumesBitForBit) {
    const HeadFiles h = head_files();
    Engine held(EngineVolume(h.held), FeatureSpec::recommended_scalar(), TrainingOptions{});
    Engine pieces(streamed(h), FeatureSpec::recommended_scalar(), TrainingOptions{});
    for (const Stroke& s : strokes_on_three_axes()) {
        held.paint(s);
        pieces.paint(s);
    }
    expect_same_samples(pieces.painted_samples(), held.painted_samples());
    ASSERT_TRUE(held.undo() && pieces.undo());
    expect_same_samples(pieces.painted_samples(), held.painted_samples());
    EXPECT_GT(pieces.painted_samples().size(), 100u);
}

TEST(EngineSource, ClassifiedSlicesEqualTheHeldVolumesBitForBit) {
    const HeadFiles h = head_files();
    const auto trained = test::trained_engine(h.held);
    const Session session = trained->to_session("head", "hash");
    const auto held = Engine::restore(EngineVolume(h.held), session);
    const auto pieces = Engine::restore(streamed(h), session);
    const Dims d = h.held->dims();
    for (int axis = 0; axis < 3; ++axis)
        for (const std::int64_t index : {std::int64_t(0), std::int64_t(41), std::int64_t(79)}) {
            const auto [w, hh] = slice_size(d, axis);
            std::vector<float> want(std::size_t(w * hh)), got(want.size());
            ASSERT_TRUE(held->classify_slice(0, axis, index, want));
            ASSERT_TRUE(pieces->classify_slice(0, axis, index, got));
            EXPECT_TRUE(got == want) << "axis " << axis << " index " << index;
        }
    // The overview's plane is classified at the overview's size.
    const SlicePlane coarse = overview_plane(pieces->voxels(), 2, 41);
    EXPECT_EQ(coarse.local_index, 10);
    const auto [cw, ch] = picture_size(coarse);
    EXPECT_EQ(cw, 20);
    std::vector<float> p(std::size_t(cw * ch), -1.0f);
    ASSERT_TRUE(pieces->classify_plane(0, coarse, p));
    EXPECT_GE(*std::min_element(p.begin(), p.end()), 0.0f);
}

TEST(EngineSource, SlicersShowTheOverviewUntilLevelZerosPlaneIsIn) {
    const HeadFiles h = head_files();
    Engine engine(streamed(h), FeatureSpec::recommended_scalar(), TrainingOptions{});
    PlaneLoader loader(engine.voxels());
    const SlicePlane first = loader.plane(1, 1, 37, 1);
    EXPECT_FALSE(first.full_resolution());
    EXPECT_EQ(picture_size(first)[0], 20);
    loader.wait_idle();
    EXPECT_TRUE(loader.take_arrival());
    const SlicePlane full = loader.plane(1, 1, 37, 1);
    ASSERT_TRUE(full.full_resolution());
    const RgbImage got = grey_plane(full, engine.display_range());
    const RgbImage want = grey_slice(*h.held, 1, 37, engine.display_range());
    EXPECT_EQ(got.width, want.width);
    EXPECT_TRUE(got.rgb == want.rgb);
    // Another plane of the same slicer replaces the request; the old one stays until it is in.
    EXPECT_FALSE(loader.plane(1, 1, 38, 1).full_resolution());
    loader.wait_idle();
    EXPECT_TRUE(loader.plane(1, 1, 38, 1).full_resolution());
}

// A source whose level 0 cannot be read: the disk went away under it.
class FailingLevelZero final : public VoxelSource {
  public:
    explicit FailingLevelZero(std::shared_ptr<const VoxelSource> s) : s_(std::move(s)) {}
    const SourceLayout& layout() const override { return s_->layout(); }
    std::string name() const override { return "lost.h5"; }
    void read(int level, const VoxelBox& box, std::span<std::byte> out) const override {
        if (level == 0) throw std::runtime_error("lost.h5: input/output error");
        s_->read(level, box, out);
    }

  private:
    std::shared_ptr<const VoxelSource> s_;
};

TEST(EngineSource, APlaneThatCannotBeReadIsSaidOnceAndTheOverviewStays) {
    const HeadFiles h = head_files();
    PlaneLoader loader(
        EngineVolume(std::make_shared<FailingLevelZero>(h.source), 1 << 20, kSmallOverview));
    EXPECT_FALSE(loader.plane(0, 2, 5, 1).full_resolution());
    loader.wait_idle();
    EXPECT_NE(loader.take_error().find("lost.h5"), std::string::npos);
    EXPECT_FALSE(loader.plane(0, 2, 5, 1).full_resolution());
    loader.wait_idle();
    EXPECT_EQ(loader.take_error(), "");  // not asked again
}

TEST(EngineSource, RenderersGetItsPyramidBrickByBrickAndNoWholeVolume) {
    const HeadFiles h = head_files();
    Engine engine(streamed(h), FeatureSpec::recommended_scalar(), TrainingOptions{});
    protocol::ServerOptions options;
    options.listen.port = 0;
    options.log = [](const std::string&) {};
    WeightServer server(engine, options);
    const auto remote = protocol::RemoteSource::open(
        protocol::testing::fast_client_options(server.server().port()), 3s);
    EXPECT_EQ(remote->layout().levels.size(), h.source->layout().levels.size());
    EXPECT_EQ(remote->description().id, parse_volume_hash(source_hash(engine.voxels())));
    const VoxelBox box{{30, 31, 32}, {50, 40, 70}};
    std::vector<std::byte> a(std::size_t(box.count()) * 2), b(a.size());
    remote->read(0, box, a);
    h.source->read(0, box, b);
    EXPECT_TRUE(a == b);
}

// A volume held whole but too big to send before a first frame is served with its pyramid too:
// each level the 2x2x2 means of the one below, as a file's pyramid would be.
TEST(EngineSource, AHeldVolumeOverTheThresholdIsServedWithCoarserLevels) {
    const HeadFiles h = head_files();
    Engine engine(EngineVolume(h.held), FeatureSpec::recommended_scalar(), TrainingOptions{});
    protocol::ServerOptions options;
    options.listen.port = 0;
    options.log = [](const std::string&) {};
    WeightServer server(engine, options, 1 << 10);
    const auto remote = protocol::RemoteSource::open(
        protocol::testing::fast_client_options(server.server().port()), 3s);
    const SourceLayout& l = remote->layout();
    ASSERT_EQ(l.levels.size(), 2u);  // 80, 40 (pyramid_dims stops at 64 or below)
    EXPECT_EQ(l.levels[1].dims, (Dims{40, 40, 40}));
    EXPECT_EQ(remote->description().id, volume_hash(*h.held));
    const VoxelBox all{{0, 0, 0}, {40, 40, 40}};
    const std::size_t bytes = std::size_t(all.count()) * voxel_bytes(l);
    std::vector<std::byte> got(bytes), want(bytes);
    remote->read(1, all, got);
    downsample_from(InMemorySource(h.held), 0, all, want);
    EXPECT_TRUE(got == want);
    // Below the threshold, one level, as before.
    WeightServer plain(engine, options);
    const auto one = protocol::RemoteSource::open(
        protocol::testing::fast_client_options(plain.server().port()), 3s);
    EXPECT_EQ(one->layout().levels.size(), 1u);
}

TEST(EngineSource, AFileOverTheBudgetIsReadInPiecesAndKeepsItsHash) {
    const HeadFiles h = head_files();
    const std::string nii = (testing::scratch_dir() / "head.nii").string();
    write_nifti(nii, *h.held);
    LoadOptions small;
    small.memory_budget = 64 << 10;
    const EngineVolume pieces = open_engine_volume(nii, small);
    EXPECT_FALSE(pieces.held());
    EXPECT_TRUE(open_engine_volume(nii, {}).held());
    EXPECT_EQ(source_hash(open_engine_volume(nii, small)), source_hash(pieces));
    EXPECT_NE(source_hash(pieces), source_hash(EngineVolume(h.source, 1 << 20, kSmallOverview)));
    EXPECT_NE(describe(pieces).find("read in pieces"), std::string::npos);
}

// A headless run on a file over the budget reads it in pieces: it trains on the strokes and
// exports the labels the same volume held whole gives; a ground truth, scored against the whole
// volume classified, is refused naming both files.
TEST(EngineSource, AHeadlessRunOverTheBudgetTrainsAndExportsInPieces) {
    const HeadFiles h = head_files();
    const auto dir = testing::scratch_dir();
    const std::string nii = (dir / "head.nii").string();
    write_nifti(nii, *h.held);
    std::ofstream(dir / "brain.json")
        << R"({"format": "volpaint-strokes/1", "material": {"name": "brain"}, "strokes": [)"
        << R"({"axis": 2, "center": [40, 40, 40], "radius": 8, "paint": "material"},)"
        << R"({"axis": 2, "center": [3, 3, 40], "radius": 3, "paint": "background"},)"
        << R"({"axis": 0, "center": [40, 76, 40], "radius": 3, "paint": "background"}]})";
    HeadlessOptions o;
    o.volume = nii;
    o.strokes = {(dir / "brain.json").string()};
    o.train_seconds = 0.3;
    o.load.memory_budget = 64 << 10;
    o.export_labels = (dir / "labels.nii").string();
    o.export_weights = (dir / "weights.json").string();
    const auto engine = run_headless(o, nullptr);
    EXPECT_FALSE(engine->voxels().held());
    ASSERT_TRUE(engine->live().weights);
    // The same weights on the volume held whole give the same labels, voxel for voxel.
    ApplyOptions a;
    a.weights = o.export_weights;
    a.volume = nii;
    a.export_labels = (dir / "labels_whole.nii").string();
    apply_classifier(a);
    const LabelVolume pieces = load_mask(o.export_labels), whole = load_mask(a.export_labels);
    EXPECT_GT(pieces.count_nonzero(), 0);
    EXPECT_TRUE(pieces.data() == whole.data());

    o.ground_truth = nii;
    try {
        run_headless(o, nullptr);
        FAIL() << "a ground truth was accepted on a volume read in pieces";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("read in pieces"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace volpaint
