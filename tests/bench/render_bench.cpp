// Milliseconds per 512 x 512 frame, off-screen on whatever GL OSMesa gives (llvmpipe here):
// live network in the shader, a baked frozen material, and a plain 1-D transfer function, for a
// 128^3 and a 256^3 head phantom and Colin27 (181 x 217 x 181). Each case renders 3 warm-up
// frames, then 20 timed ones, and reports their median as the counter median_ms.
// Usage: volpaint-bench-render [--colin27 PATH] [--size N] [google benchmark flags]
#include <algorithm>
#include <chrono>
#include <cstring>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "common/volume/phantom.h"
#include "common/volume/volume_io.h"
#include "renderer/band_network.h"
#include "renderer/osmesa_context.h"
#include "renderer/scene_builder.h"
#include "renderer/volume_renderer.h"

namespace {
using namespace volpaint;

constexpr int kWarmUp = 3;
constexpr int kFrames = 20;

struct BenchConfig {
    std::string colin27;
    int size = 512;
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

BenchConfig take_config(int& argc, char** argv) {
    BenchConfig c;
    int out = 1;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--colin27") && i + 1 < argc)
            c.colin27 = argv[++i];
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
    for (const std::string name : {"128", "colin27", "256"})
        for (const std::string mode : {"live", "baked", "tf1d"})
            benchmark::RegisterBenchmark(
                ("render/" + mode + "/" + name + "/" + std::to_string(config.size)).c_str(),
                render_case, mode, name, &config)
                ->Iterations(1)
                ->Unit(benchmark::kMillisecond);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
