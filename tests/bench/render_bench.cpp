// Milliseconds per frame, off-screen on whatever GL OSMesa gives (llvmpipe here).
// Real scenes first: the networks the project trains from its bundled Colin27 strokes (brain;
// brain frozen + scalp live, scripts/run.sh's scene), loaded from the weight files
// scripts/bench_render.sh trains, with their own styles (the default opacity ramp): the live
// path auto chooses, each path forced, all baked; idle (one weight version) and while training
// (a new version every frame, as a trainer sends them); 512^2 and 1024^2.
// Then the band-network cases (a hand-made band over the tissue values: an easy case, named as
// such): live in the shader, baked, and a 1-D transfer function, on 128^3 and 256^3 phantoms and
// Colin27. Each case renders warm-up frames, then 20 timed ones, and reports their median.
// Usage: volpaint-bench-render [--colin27 PATH] [--real-brain W.json] [--real-two W.json]
//                              [--large V.nii.gz --large-weights W.json]
//                              [--size N] [--eight-bit-taps] [google benchmark flags]
// large/512: a large volume (Colin27 resampled to 512^3, its brain network) on whole textures and
// through the brick atlas (--bricks on), two renderers in one process, their frames
// interleaved round by round so that both see the same load: whole_ms, bricked_ms and their
// CPU times.
#include <algorithm>
#include <chrono>
#include <cstring>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "common/session/weight_set_io.h"
#include "common/volume/phantom.h"
#include "common/volume/volume_io.h"
#include "renderer/band_network.h"
#include "renderer/live_path.h"
#include "renderer/osmesa_context.h"
#include "renderer/scene_builder.h"
#include "renderer/volume_renderer.h"

namespace {
using namespace volpaint;

constexpr int kWarmUp = 3;
constexpr int kFrames = 20;

struct BenchConfig {
    std::string colin27;
    std::string real_brain, real_two;  // volpaint-weights/1 files trained from the strokes
    std::string large, large_weights;  // a 512^3 volume and its network
    int size = 512;
    bool eight_bit_taps = false;  // --eight-bit-taps: RGBA8 taps for 8-bit stored volumes
};

// Volumes are loaded or generated once and shared by the three modes.
std::shared_ptr<const Volume> volume_for(const std::string& name, const BenchConfig& config) {
    static std::map<std::string, std::shared_ptr<const Volume>> cache;
    auto& v = cache[name];
    if (!v) {
        if (name == "colin27")
            v = std::make_shared<Volume>(load_volume(config.colin27));
        else
            v = std::make_shared<Volume>(make_head_phantom(std::stoi(name), 7).volume);
    }
    return v;
}

// A band over the tissue values with 8 hidden units (the paper's scalar spec: 11 inputs).
WeightSet bench_network(const std::string& volume) {
    const FeatureSpec spec = FeatureSpec::paper_scalar();
    return volume == "colin27" ? make_band_network(spec, 60, 130, 8)
                               : make_band_network(spec, 70, 135, 8);
}

RenderScene scene_for(const std::string& mode, const std::string& name, const BenchConfig& config) {
    auto volume = volume_for(name, config);
    if (mode == "tf1d") return make_transfer_function_scene(volume);
    return make_weight_scene(volume, FeatureSpec::paper_scalar(), {bench_network(name)},
                             mode == "baked" ? LiveChoice::AllFrozen : LiveChoice::LastLive);
}

void render_case(benchmark::State& state, std::string mode, std::string name,
                 const BenchConfig* config) {
    if (name == "colin27" && config->colin27.empty()) {
        state.SkipWithError("no --colin27 PATH given");
        return;
    }
    OsMesaContext context(config->size, config->size);
    VolumeRenderer renderer(context);
    renderer.set_eight_bit_taps(config->eight_bit_taps);
    renderer.set_scene(scene_for(mode, name, *config));
    renderer.update_weights(bench_network(name));
    const OrbitCamera camera;
    const RenderSettings settings;
    std::vector<double> ms, cpu_ms;
    for (auto _ : state) {
        ms.clear();
        cpu_ms.clear();
        for (int i = 0; i < kWarmUp + kFrames; ++i) {
            const std::clock_t cpu_start = std::clock();
            const auto start = std::chrono::steady_clock::now();
            renderer.render(camera, settings);
            context.gl().Finish();
            const auto end = std::chrono::steady_clock::now();
            if (i < kWarmUp) continue;
            ms.push_back(std::chrono::duration<double, std::milli>(end - start).count());
            cpu_ms.push_back(1000.0 * double(std::clock() - cpu_start) / CLOCKS_PER_SEC);
        }
    }
    std::sort(ms.begin(), ms.end());
    std::sort(cpu_ms.begin(), cpu_ms.end());
    state.counters["median_ms"] = ms[ms.size() / 2];
    // CPU time of all llvmpipe threads: on a machine shared with other jobs wall time rises but
    // this does not; divided by the rasteriser's thread count it estimates an idle frame.
    state.counters["median_cpu_ms"] = cpu_ms[cpu_ms.size() / 2];
    state.counters["min_ms"] = ms.front();
    state.counters["max_ms"] = ms.back();
    state.SetLabel(context.describe());
}

// A real scene: Colin27 and a weight file's networks, the last live, its styles kept.
RenderScene real_scene(const std::string& weights_path, const BenchConfig& config,
                       LiveChoice choice, std::vector<WeightSet>& weights) {
    WeightFile file = load_weights_json(weights_path);
    weights = file.weight_sets;
    return make_weight_scene(volume_for("colin27", config),
                             file.spec.value_or(FeatureSpec::paper_squared_scalar()), weights,
                             choice, file.styles);
}

// mode: auto | shader | bake (the live path) or frozen (every material baked). training: each
// frame gets a new version of the live weights first (the bake path re-bakes it), and that
// time is part of the frame.
void render_real(benchmark::State& state, std::string scene_name, std::string mode, int size,
                 bool training, const BenchConfig* config) {
    const std::string& path = scene_name == "brain" ? config->real_brain : config->real_two;
    if (path.empty() || config->colin27.empty()) {
        state.SkipWithError(
            "no --real-brain/--real-two weights or no --colin27 (scripts/bench_render.sh trains "
            "them)");
        return;
    }
    std::vector<WeightSet> weights;
    const RenderScene scene = real_scene(
        path, *config, mode == "frozen" ? LiveChoice::AllFrozen : LiveChoice::LastLive, weights);
    OsMesaContext context(size, size);
    VolumeRenderer renderer(context);
    renderer.set_eight_bit_taps(config->eight_bit_taps);
    if (mode != "frozen") renderer.set_live_path(parse_live_path(mode));
    renderer.set_scene(scene);
    for (const WeightSet& w : weights) renderer.update_weights(w);
    const OrbitCamera camera{.azimuth_deg = 30, .elevation_deg = 15};
    const RenderSettings settings;
    WeightSet live = weights.back();
    constexpr int kRealWarmUp = 10;  // auto decides within its first 8 frames
    std::vector<double> ms;
    for (auto _ : state) {
        for (int i = 0; i < kRealWarmUp + kFrames; ++i) {
            const auto start = std::chrono::steady_clock::now();
            if (training) {
                ++live.version;
                renderer.update_weights(live);
            }
            renderer.render(camera, settings);
            context.gl().Finish();
            const auto end = std::chrono::steady_clock::now();
            if (i >= kRealWarmUp)
                ms.push_back(std::chrono::duration<double, std::milli>(end - start).count());
        }
    }
    std::sort(ms.begin(), ms.end());
    state.counters["median_ms"] = ms[ms.size() / 2];
    state.counters["min_ms"] = ms.front();
    state.counters["max_ms"] = ms.back();
    state.SetLabel(context.describe() + "; live path " + to_string(renderer.live_path()) +
                   (renderer.live_path_decision().empty() ? std::string()
                                                          : ": " + renderer.live_path_decision()));
}

// One renderer of the large scene, whole or bricked, in its own context; the live path as the
// renderer program picks it (auto: bake, the shader path's textures exceed the budget).
struct LargeView {
    OsMesaContext context;
    VolumeRenderer renderer{context};
    std::vector<double> ms, cpu_ms;
    LargeView(int size, const RenderScene& scene, const std::vector<WeightSet>& weights,
              BrickMode bricks)
        : context(size, size) {
        renderer.set_live_path(LivePath::Auto);
        renderer.set_brick_mode(bricks);
        renderer.set_scene(scene);
        for (const WeightSet& w : weights) renderer.update_weights(w);
    }
    void frames(int warm_up, int timed) {
        context.make_current();
        for (int i = 0; i < warm_up + timed; ++i) {
            const std::clock_t cpu_start = std::clock();
            const auto start = std::chrono::steady_clock::now();
            renderer.render(OrbitCamera{}, RenderSettings{});
            context.gl().Finish();
            if (i < warm_up) continue;
            ms.push_back(
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count());
            cpu_ms.push_back(1000.0 * double(std::clock() - cpu_start) / CLOCKS_PER_SEC);
        }
    }
};

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

void render_large(benchmark::State& state, const BenchConfig* config) {
    if (config->large.empty() || config->large_weights.empty()) {
        state.SkipWithError("no --large VOLUME --large-weights W.json (scripts/bench_render.sh)");
        return;
    }
    const auto volume = std::make_shared<const Volume>(load_volume(config->large));
    WeightFile file = load_weights_json(config->large_weights);
    const RenderScene scene =
        make_weight_scene(volume, file.spec.value_or(FeatureSpec::paper_scalar()), file.weight_sets,
                          LiveChoice::LastLive, file.styles);
    LargeView whole(config->size, scene, file.weight_sets, BrickMode::Off);
    LargeView bricked(config->size, scene, file.weight_sets, BrickMode::On);
    for (auto _ : state)
        for (int round = 0; round < 4; ++round)
            for (LargeView* v : {&whole, &bricked}) v->frames(2, 5);
    state.counters["whole_ms"] = median(whole.ms);
    state.counters["bricked_ms"] = median(bricked.ms);
    state.counters["whole_cpu_ms"] = median(whole.cpu_ms);
    state.counters["bricked_cpu_ms"] = median(bricked.cpu_ms);
    state.SetLabel(whole.context.describe() + "; " + brick_summary(*bricked.renderer.bricks()));
}

void register_real_cases(const BenchConfig& config) {
    const auto add = [&](const std::string& scene, const std::string& mode, int size,
                         bool training) {
        const std::string name = "real/" + scene + "/" + mode + (training ? "_training" : "") +
                                 "/" + std::to_string(size);
        benchmark::RegisterBenchmark(name.c_str(), render_real, scene, mode, size, training,
                                     &config)
            ->Iterations(1)
            ->Unit(benchmark::kMillisecond);
    };
    for (const std::string scene : {"brain", "two"}) {
        for (const std::string mode : {"auto", "shader", "bake", "frozen"})
            add(scene, mode, config.size, false);
        for (const std::string mode : {"auto", "shader", "bake"})
            add(scene, mode, config.size, true);
    }
    add("brain", "auto", 1024, false);
    benchmark::RegisterBenchmark("large/512", render_large, &config)
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
}

BenchConfig take_config(int& argc, char** argv) {
    BenchConfig c;
    int out = 1;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--colin27") && i + 1 < argc)
            c.colin27 = argv[++i];
        else if (!std::strcmp(argv[i], "--real-brain") && i + 1 < argc)
            c.real_brain = argv[++i];
        else if (!std::strcmp(argv[i], "--real-two") && i + 1 < argc)
            c.real_two = argv[++i];
        else if (!std::strcmp(argv[i], "--large") && i + 1 < argc)
            c.large = argv[++i];
        else if (!std::strcmp(argv[i], "--large-weights") && i + 1 < argc)
            c.large_weights = argv[++i];
        else if (!std::strcmp(argv[i], "--eight-bit-taps"))
            c.eight_bit_taps = true;
        else if (!std::strcmp(argv[i], "--size") && i + 1 < argc)
            c.size = std::stoi(argv[++i]);
        else
            argv[out++] = argv[i];
    }
    argc = out;
    return c;
}
}  // namespace

int main(int argc, char** argv) {
    static const BenchConfig config = take_config(argc, argv);
    register_real_cases(config);
    for (const std::string name : {"128", "colin27", "256"})
        for (const std::string mode : {"live", "baked", "tf1d"})
            benchmark::RegisterBenchmark(
                ("band/" + mode + "/" + name + "/" + std::to_string(config.size)).c_str(),
                render_case, mode, name, &config)
                ->Iterations(1)
                ->Unit(benchmark::kMillisecond);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
