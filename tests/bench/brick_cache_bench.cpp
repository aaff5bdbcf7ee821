// Reading a volume in pieces: a 512^3 uint16 raw file (written into a temporary folder) read
// whole brick by brick through its mapped source and through pread (MB/s, the file's pages
// dropped from the page cache first, then held there), and slices (xy, xz, yz through the middle)
// read through the brick cache cold (empty cache, file pages dropped) and warm (the same slice
// again). Prints `figure NAME VALUE UNIT` lines; medians of --repeats runs.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/volume/brick_cache.h"
#include "common/volume/file_voxel_source.h"
#include "common/volume/voxel_file_layout.h"
#include "tests/bench/bench_main.h"

namespace volpaint {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr std::int64_t kEdge = 512;

// A temporary folder, removed with what it holds.
struct TempFolder {
    fs::path path;
    TempFolder() {
        std::string name = (fs::temp_directory_path() / "volpaint-cache-bench-XXXXXX").string();
        if (!::mkdtemp(name.data())) throw std::runtime_error("cannot make a temporary folder");
        path = name;
    }
    ~TempFolder() { fs::remove_all(path); }
};

// 512^3 uint16 voxels holding a pattern, and its sidecar.
std::string write_volume(const fs::path& dir) {
    const fs::path raw = dir / "v512.raw";
    std::ofstream out(raw, std::ios::binary);
    std::vector<std::uint16_t> plane(kEdge * kEdge);
    for (std::int64_t z = 0; z < kEdge; ++z) {
        for (std::size_t i = 0; i < plane.size(); ++i)
            plane[i] = static_cast<std::uint16_t>(i * 7 + z * 13);
        out.write(reinterpret_cast<const char*>(plane.data()),
                  static_cast<std::streamsize>(plane.size() * 2));
    }
    std::ofstream(raw.string() + ".json")
        << R"({"format": "volpaint-raw/1", "dims": [512, 512, 512], "datatype": "uint16", "file": "v512.raw"})";
    return raw.string() + ".json";
}

// Drops the file's pages from the page cache, so the next read comes from the disk.
void drop_pages(const std::string& file) {
    const int fd = ::open(file.c_str(), O_RDONLY);
    if (fd < 0) return;
    ::fdatasync(fd);
    ::posix_fadvise(fd, 0, 0, POSIX_FADV_DONTNEED);
    ::close(fd);
}

double seconds_of(const std::function<void()>& work) {
    const auto start = Clock::now();
    work();
    return std::chrono::duration<double>(Clock::now() - start).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

void read_all_bricks(const VoxelSource& source) {
    const BrickGrid grid(source.layout().dims());
    std::vector<std::byte> brick(std::size_t{64 * 64 * 64} * voxel_bytes(source.layout()));
    for (std::int64_t i = 0; i < grid.brick_count(); ++i) {
        const VoxelBox box = grid.box(grid.unlinear(i));
        source.read(0, box, std::span(brick).first(static_cast<std::size_t>(box.count()) * 2));
    }
}

void figure(const std::string& name, double value, const char* unit) {
    std::printf("figure %s %.3f %s\n", name.c_str(), value, unit);
}

void bench_whole_reads(const VoxelFileLayout& file, int repeats) {
    const double mib = double(kEdge * kEdge * kEdge * 2) / (1 << 20);
    for (const auto& [name, access] :
         {std::pair{"mmap", FileAccess::Mapped}, std::pair{"pread", FileAccess::Pread}}) {
        std::vector<double> cold, warm;
        for (int r = 0; r < repeats; ++r) {
            const FileVoxelSource source(file, false, access);
            drop_pages(file.data_file);
            cold.push_back(seconds_of([&] { read_all_bricks(source); }));
            warm.push_back(seconds_of([&] { read_all_bricks(source); }));
        }
        figure(std::string("bricks_512_uint16_") + name + "_cold_mb_s", mib / median(cold),
               "MiB/s");
        figure(std::string("bricks_512_uint16_") + name + "_warm_mb_s", mib / median(warm),
               "MiB/s");
    }
}

void bench_slices(const VoxelFileLayout& file, int repeats) {
    const std::int64_t mid = kEdge / 2;
    const std::pair<const char*, VoxelBox> slices[] = {
        {"xy", {{0, 0, mid}, {kEdge, kEdge, mid + 1}}},
        {"xz", {{0, mid, 0}, {kEdge, mid + 1, kEdge}}},
        {"yz", {{mid, 0, 0}, {mid + 1, kEdge, kEdge}}}};
    std::vector<std::byte> out(std::size_t(kEdge * kEdge) * 2);
    for (const auto& [name, box] : slices) {
        std::vector<double> cold, warm, direct;
        for (int r = 0; r < repeats; ++r) {
            auto source = std::make_shared<const FileVoxelSource>(file, false);
            const FileVoxelSource& uncached = *source;
            const BrickCache cache(source, std::uint64_t{1} << 30);
            drop_pages(file.data_file);
            cold.push_back(seconds_of([&] { cache.read(0, box, out); }));
            warm.push_back(seconds_of([&] { cache.read(0, box, out); }));
            direct.push_back(seconds_of([&] { uncached.read(0, box, out); }));
        }
        const std::string stem = std::string("slice_") + name + "_512_uint16_";
        figure(stem + "cache_cold_ms", 1e3 * median(cold), "ms");
        figure(stem + "cache_warm_ms", 1e3 * median(warm), "ms");
        figure(stem + "mapped_uncached_ms", 1e3 * median(direct), "ms");
    }
}

int run(int argc, char** argv) {
    const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
    const TempFolder dir;
    const std::string sidecar = write_volume(dir.path);
    const VoxelFileLayout file = *raw_voxel_file(sidecar, false);
    bench_whole_reads(file, repeats);
    bench_slices(file, repeats);
    return 0;
}

}  // namespace
}  // namespace volpaint

int main(int argc, char** argv) {
    return volpaint::run_bench_main("volpaint-bench-brick-cache", volpaint::run, argc, argv);
}
