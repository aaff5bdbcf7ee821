// Load time of real and synthetic volumes: Colin27 (gzip NIfTI) and a 256^3 head phantom.
#include <filesystem>

#include <benchmark/benchmark.h>

#include "common/volume/phantom.h"
#include "common/volume/volume_io.h"

namespace {

constexpr const char* kColin27 = "/usr/share/mricron/templates/ch2.nii.gz";

void BM_LoadColin27(benchmark::State& state) {
    if (!std::filesystem::exists(kColin27)) {
        state.SkipWithError("mricron-data is not installed");
        return;
    }
    for (auto _ : state) benchmark::DoNotOptimize(volpaint::load_volume(kColin27));
}
BENCHMARK(BM_LoadColin27)->Unit(benchmark::kMillisecond)->Repetitions(7);

void BM_HeadPhantom256(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(volpaint::make_head_phantom(256, 1));
}
BENCHMARK(BM_HeadPhantom256)->Unit(benchmark::kMillisecond)->Repetitions(3);

}  // namespace

BENCHMARK_MAIN();
