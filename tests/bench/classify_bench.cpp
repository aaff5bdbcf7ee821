// Whole-volume CPU classification of a 256^3 volume: 11-8-1 and 11-20-1 (the paper's scalar
// inputs), 32-8-1 (the trainer's default inputs) beside its arithmetic floor, 42-8-1 (RGB,
// 12 neighbours), and the plain scalar reference for 11-8-1.
#include <benchmark/benchmark.h>
#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <thread>
#include <vector>

#include "common/base/random.h"
#include "common/classify/classify.h"
#include "common/features/normalisation.h"
#include "common/learning/network.h"

namespace volpaint {
namespace {

constexpr std::int64_t kSize = 256;

Volume make_volume(int channels) {
    Volume v({kSize, kSize, kSize}, channels);
    SplitMix64 rng(1);
    std::size_t i = 0;
    for (int z = 0; z < kSize; ++z)
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x)
                for (int c = 0; c < channels; ++c, ++i)
                    v.floats()[i] = 100.0f * (std::sin(0.05f * x + c) * std::cos(0.07f * y) +
                                              std::sin(0.03f * z)) +
                                    10.0f * rng.unit();
    return v;
}

const Volume& volume(int channels) {
    static const Volume scalar = make_volume(1);
    static const Volume rgb = make_volume(3);
    return channels == 1 ? scalar : rgb;
}

WeightSet weights(const Volume& v, const FeatureSpec& spec, int hidden) {
    Network net(spec.input_count(), hidden, 7);
    return net.export_folded(normalisation_from_volume(v, spec));
}

void run(benchmark::State& state, const FeatureSpec& spec, int hidden, bool reference,
         int threads = 0) {
    const Volume& v = volume(spec.channels);
    const WeightSet w = weights(v, spec, hidden);
    std::vector<float> out(v.dims().count());
    for (auto _ : state) {
        if (reference)
            classify_volume_reference(v, spec, w, out);
        else
            classify_volume(v, spec, w, out, {threads});
        benchmark::DoNotOptimize(out.data());
    }
    state.counters["voxels_per_s"] =
        benchmark::Counter(double(v.dims().count()), benchmark::Counter::kIsIterationInvariantRate);
    state.SetLabel(reference ? "scalar reference" : best_kernel_name());
}

// The multiply-adds a voxel needs at least: every input that is not a function of position
// alone times every hidden unit, plus the output layer. Position and its encodings are constant
// along a row or tabulated along it, so they cost an add per hidden unit at most.
double floor_multiply_adds(const FeatureSpec& spec, int hidden) {
    const std::vector<FeatureInput> inputs = spec.inputs();
    const auto varying = std::count_if(inputs.begin(), inputs.end(),
                                       [](const FeatureInput& in) { return !in.axis_only(); });
    return double(varying) * hidden + hidden;
}

// The trainer's default inputs (32: value, gradient, 6 neighbours, position, its squares and
// 3 octaves of encodings) with 8 hidden units; multiply_adds is the whole volume's floor.
void classify_256_32x8(benchmark::State& s) {
    const FeatureSpec spec = FeatureSpec::recommended_scalar();
    run(s, spec, 8, false);
    s.counters["multiply_adds"] = floor_multiply_adds(spec, 8) * double(kSize * kSize * kSize);
}

// Independent chains of 512-bit FMAs, enough to cover the FMA latency on every FMA pipe; fully
// unrolled so that the chains stay in registers.
__attribute__((target("avx512f"))) float fma_chains(std::int64_t rounds) {
    constexpr int kChains = 16;
    __m512 acc[kChains];
#pragma GCC unroll 16
    for (int c = 0; c < kChains; ++c) acc[c] = _mm512_set1_ps(1.0f + 1e-3f * c);
    const __m512 a = _mm512_set1_ps(0.999999f), b = _mm512_set1_ps(1e-7f);
    for (std::int64_t r = 0; r < rounds; ++r)
#pragma GCC unroll 16
        for (int c = 0; c < kChains; ++c) acc[c] = _mm512_fmadd_ps(acc[c], a, b);
    alignas(64) float lanes[16];
    float sum = 0.0f;
    for (int c = 0; c < kChains; ++c) {
        _mm512_store_ps(lanes, acc[c]);
        for (float v : lanes) sum += v;
    }
    return sum;
}

// The machine's FMA peak: the chains above on every hardware thread at once, the calling thread
// taking one share as classify_volume's does (so both CPU times are one core's). The counter
// multiply_adds is one iteration's single-precision multiply-adds (a GFLOP counts two).
void fma_peak(benchmark::State& state) {
    constexpr std::int64_t kRounds = 1'000'000;  // 16 chains x 16 lanes: 256 M multiply-adds
    const int threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    for (auto _ : state) {
        std::vector<float> sums(threads);
        {
            std::vector<std::jthread> pool;
            for (int t = 1; t < threads; ++t)
                pool.emplace_back([&sums, t] { sums[t] = fma_chains(kRounds); });
            sums[0] = fma_chains(kRounds);
        }
        benchmark::DoNotOptimize(sums.data());
    }
    state.counters["multiply_adds"] = double(threads) * kRounds * 16 * 16;
}

void classify_256_11x8(benchmark::State& s) {
    run(s, FeatureSpec::paper_scalar(), 8, false);
}
void classify_256_42x8(benchmark::State& s) {
    run(s, FeatureSpec::paper_rgb(12), 8, false);
}
void classify_256_11x20(benchmark::State& s) {
    run(s, FeatureSpec::paper_scalar(), 20, false);
}
void classify_256_11x8_scalar(benchmark::State& s) {
    run(s, FeatureSpec::paper_scalar(), 8, true);
}
// One thread: its CPU time is the per-core cost, whatever else the machine is running.
void classify_256_11x8_1thread(benchmark::State& s) {
    run(s, FeatureSpec::paper_scalar(), 8, false, 1);
}
void classify_256_42x8_1thread(benchmark::State& s) {
    run(s, FeatureSpec::paper_rgb(12), 8, false, 1);
}
void classify_256_11x8_u8(benchmark::State& state) {
    const Volume& v = volume(1);
    const FeatureSpec spec = FeatureSpec::paper_scalar();
    const WeightSet w = weights(v, spec, 8);
    std::vector<std::uint8_t> out(v.dims().count());
    for (auto _ : state) {
        classify_volume(v, spec, w, std::span<std::uint8_t>(out));
        benchmark::DoNotOptimize(out.data());
    }
}

// One slice of the trainer's live view, one thread as the trainer runs it: the recommended
// 32-input spec with 16 hidden units on the 256^3 volume, slice normal to axis state.range(0).
void classify_slice_256_14x16(benchmark::State& state) {
    const Volume& v = volume(1);
    const FeatureSpec spec = FeatureSpec::recommended_scalar();
    const WeightSet w = weights(v, spec, 16);
    const int axis = static_cast<int>(state.range(0));
    std::vector<float> out(kSize * kSize);
    for (auto _ : state) {
        classify_slice(v, spec, w, axis, kSize / 2, out, {.threads = 1});
        benchmark::DoNotOptimize(out.data());
    }
}

BENCHMARK(classify_256_11x8)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(classify_256_32x8)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(fma_peak)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(0.5);
BENCHMARK(classify_256_42x8)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(classify_256_11x20)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(classify_256_11x8_1thread)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(classify_256_42x8_1thread)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(classify_256_11x8_u8)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);
BENCHMARK(classify_slice_256_14x16)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK(classify_256_11x8_scalar)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1)
    ->Repetitions(1);

}  // namespace
}  // namespace volpaint

BENCHMARK_MAIN();
