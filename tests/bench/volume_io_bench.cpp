// Load time of real and synthetic volumes: Colin27 (gzip NIfTI) and a 256^3 head phantom; what
// reading DICOM in a child process costs (common/volume/child_read.h): a one-voxel read from a
// parent holding 1 GiB (the fork), a 256^3 float volume handed back (its copies), and a DICOM
// file from pydicom's test files read through it.
#include <cstring>
#include <filesystem>
#include <vector>

#include <benchmark/benchmark.h>

#include "common/volume/child_read.h"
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

// The fork of a parent with 1 GiB resident, as a trainer holding a large volume is.
void BM_ChildReadFrom1GiBParent(benchmark::State& state) {
    std::vector<char> resident(std::size_t(1) << 30);
    std::memset(resident.data(), 1, resident.size());
    const volpaint::Volume voxel(volpaint::Dims{1, 1, 1}, 1);
    for (auto _ : state)
        benchmark::DoNotOptimize(volpaint::read_in_child(
            "voxel", [&] { return voxel; }, "died"));
    benchmark::DoNotOptimize(resident.data());
}
BENCHMARK(BM_ChildReadFrom1GiBParent)->Unit(benchmark::kMillisecond)->Repetitions(5);

// A 256^3 float volume (64 MiB) made in the child and handed back, against made here.
const volpaint::Volume& volume_256() {
    static const volpaint::Volume v = [] {
        volpaint::Volume made(volpaint::Dims{256, 256, 256}, 1);
        for (std::size_t i = 0; i < made.floats().size(); ++i) made.floats()[i] = float(i % 4093);
        return made;
    }();
    return v;
}

void BM_Volume256InProcess(benchmark::State& state) {
    const volpaint::Volume& v = volume_256();
    for (auto _ : state) benchmark::DoNotOptimize(volpaint::Volume(v));
}
BENCHMARK(BM_Volume256InProcess)->Unit(benchmark::kMillisecond)->Repetitions(5);

void BM_Volume256InChild(benchmark::State& state) {
    const volpaint::Volume& v = volume_256();
    for (auto _ : state)
        benchmark::DoNotOptimize(volpaint::read_in_child(
            "v", [&] { return v; }, "died"));
}
BENCHMARK(BM_Volume256InChild)->Unit(benchmark::kMillisecond)->Repetitions(5);

constexpr const char* kCtSmall =
    "/usr/lib/python3/dist-packages/pydicom/data/test_files/CT_small.dcm";

void BM_LoadCtSmallDicom(benchmark::State& state) {
    if (!std::filesystem::exists(kCtSmall)) {
        state.SkipWithError("python3-pydicom is not installed");
        return;
    }
    for (auto _ : state) benchmark::DoNotOptimize(volpaint::load_volume(kCtSmall));
}
BENCHMARK(BM_LoadCtSmallDicom)->Unit(benchmark::kMillisecond)->Repetitions(7);

}  // namespace

BENCHMARK_MAIN();
