// The trainer on a volume larger than its memory, as the window drives it: the volume opened (read
// in pieces over the memory budget), the three slicers' planes (the overview's at once, level 0's
// from the plane loader), wheel steps, and strokes painted while training runs, until the weights
// trained on them are out. Its peak memory is measured around it (scripts/bench_large.sh).
//   volpaint-bench-large-trainer --volume FILE --strokes FILE.json [--memory-budget SIZE]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "common/features/features.h"
#include "common/volume/memory_budget.h"
#include "common/volume/volume_load_flags.h"
#include "tests/bench/bench_main.h"
#include "trainer/batch/stroke_script.h"
#include "trainer/engine/engine.h"
#include "trainer/engine/slice_plane.h"
#include "trainer/window/plane_loader.h"

namespace volpaint {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

// What a slicer does with a plane before it is on screen (slicer_view.cpp): its grey picture
// with the paint on it, and its classification once there are weights.
void picture(const Engine& engine, const SlicePlane& plane) {
    RgbImage grey = grey_plane(plane, engine.display_range());
    tint_with_paint(grey, engine.live().paint, plane.axis, plane.index, engine.live().style.colour,
                    0.6f, picture_factor(plane));
    const auto [w, h] = picture_size(plane);
    std::vector<float> p(static_cast<std::size_t>(w * h));
    if (engine.classify_plane(0, plane, p))
        (void)probability_slice(p, picture_dims(plane), plane.axis);
}

struct Figures {
    double open_to_first_slices_s = 0, full_res_slices_s = 0;
    std::vector<double> step_ms, step_full_ms, stroke_ms;
    std::vector<double> paint_ms, hand_over_ms;  // the parts of a stroke's time before training
};

// Wheel steps on the axial slicer after painting (its classification drawn too), one plane each,
// `steps` of them, each shown at once (coarse until in) and then waited for at level 0.
void step_through(const Engine& engine, PlaneLoader& loader, std::int64_t reach, int steps,
                  Figures& f) {
    std::int64_t index = engine.dims().z / 2;
    for (int i = 0; i < steps; ++i) {
        ++index;
        const auto start = Clock::now();
        picture(engine, loader.plane(2, 2, index, reach));
        f.step_ms.push_back(ms_since(start));
        SlicePlane p;
        while (!(p = loader.plane(2, 2, index, reach)).full_resolution()) loader.wait_idle();
        picture(engine, p);
        f.step_full_ms.push_back(ms_since(start));
    }
}

// The file's strokes, each painted while training runs, until new weights trained after it. A
// person paints on a plane a slicer shows: each stroke's plane is brought in first, untimed.
void paint_strokes(Engine& engine, PlaneLoader& loader, std::int64_t reach,
                   const StrokeScript& script, int count, Figures& f) {
    engine.start_training();
    for (int i = 0; i < count && i < int(script.file.strokes.size()); ++i) {
        const Stroke& s = script.file.strokes[std::size_t(i)];
        while (
            !loader.plane(s.axis, s.axis, s.center[std::size_t(s.axis)], reach).full_resolution())
            loader.wait_idle();
        engine.refresh_weights();
        const std::uint64_t before = engine.version();
        const auto start = Clock::now();
        engine.paint(script.file.strokes[std::size_t(i)]);
        const double painted = ms_since(start);
        (void)engine.status();  // hands the samples over
        const double handed = ms_since(start);
        f.paint_ms.push_back(painted);
        f.hand_over_ms.push_back(handed - painted);
        if (!engine.wait_for_new_weights(before, std::chrono::seconds(30)))
            throw std::runtime_error("no new weights 30 s after a stroke");
        f.stroke_ms.push_back(ms_since(start));
    }
    engine.pause_training();
    std::printf("painted %zu strokes: %zu samples\n", f.stroke_ms.size(), engine.status().samples);
}

int run(int argc, char** argv) {
    CLI::App app{"volpaint trainer on a volume larger than memory"};
    std::string volume, strokes, budget;
    int steps = 20, stroke_count = 40;
    app.add_option("--volume", volume, "volume file")->required();
    app.add_option("--strokes", strokes, "stroke file painted on it")->required();
    app.add_option("--memory-budget", budget, "as the trainer's");
    app.add_option("--steps", steps, "wheel steps");
    app.add_option("--stroke-count", stroke_count, "strokes painted");
    CLI11_PARSE(app, argc, argv);
    LoadOptions load;
    if (!budget.empty()) load.memory_budget = parse_memory_size(budget);
    std::printf("%s\n", memory_budget_line(load).c_str());

    Figures f;
    const auto start = Clock::now();
    Engine engine(open_engine_volume(volume, load), FeatureSpec::recommended_scalar(),
                  TrainingOptions{});
    std::printf("%s\n", describe(engine.voxels()).c_str());
    const std::int64_t reach = voxel_reach(engine.spec().inputs());
    PlaneLoader loader(engine.voxels());
    const Dims d = engine.dims();
    const std::int64_t middle[3] = {d.x / 2, d.y / 2, d.z / 2};
    for (int a = 0; a < 3; ++a) picture(engine, loader.plane(a, a, middle[a], reach));
    f.open_to_first_slices_s = ms_since(start) / 1000;
    loader.wait_idle();
    for (int a = 0; a < 3; ++a) picture(engine, loader.plane(a, a, middle[a], reach));
    f.full_res_slices_s = ms_since(start) / 1000;
    paint_strokes(engine, loader, reach, read_stroke_script(strokes), stroke_count, f);
    step_through(engine, loader, reach, steps, f);

    std::printf("figure open_to_first_slices_s %.2f s\n", f.open_to_first_slices_s);
    std::printf("figure full_res_slices_s %.2f s\n", f.full_res_slices_s);
    std::printf("figure slice_step_ms %.1f ms\n", median(f.step_ms));
    std::printf("figure slice_step_full_res_ms %.1f ms\n", median(f.step_full_ms));
    std::printf("figure slice_step_full_res_ms_max %.1f ms\n",
                *std::max_element(f.step_full_ms.begin(), f.step_full_ms.end()));
    std::printf("figure stroke_to_weights_ms %.1f ms\n", median(f.stroke_ms));
    std::printf("figure stroke_to_weights_ms_max %.1f ms\n",
                *std::max_element(f.stroke_ms.begin(), f.stroke_ms.end()));
    // Its parts: the samples' features read and computed, and their hand-over to the loop.
    std::printf("figure stroke_paint_ms %.1f ms\n", median(f.paint_ms));
    std::printf("figure stroke_hand_over_ms %.1f ms\n", median(f.hand_over_ms));
    return 0;
}

}  // namespace
}  // namespace volpaint

int main(int argc, char** argv) {
    return volpaint::run_bench_main("volpaint-bench-large-trainer", volpaint::run, argc, argv);
}
