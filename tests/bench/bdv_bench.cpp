// BigDataViewer HDF5 speed: writing an N^3 uint16 volume with its pyramid (write_bdv, from a
// source in memory), or reading a written file's level 0 chunk by chunk (open_hdf5_source). MB/s
// counts level 0's bytes (N^3 x 2), the pyramid's eighth more included in the write's time. Usage:
// volpaint-bench-bdv write OUT.xml N CHUNK | read OUT.xml TAG | pyramid IN CACHE.xml (the pyramid
// cache of a file read in place, pyramid_source.h: its time and size against the input's)
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "common/volume/bdv_writer.h"
#include "common/volume/hdf5_source.h"
#include "common/volume/open_source.h"
#include "common/volume/pyramid_source.h"
#include "tests/bench/bench_main.h"

namespace volpaint {
namespace {

// An N^3 uint16 volume held in memory, read row by row.
class BufferSource final : public VoxelSource {
  public:
    explicit BufferSource(std::int64_t n) : voxels_(static_cast<std::size_t>(n * n * n)) {
        layout_.type = DataType::UInt16;
        layout_.levels = {SourceLevel{.dims = {n, n, n}}};
        for (std::size_t i = 0; i < voxels_.size(); ++i)
            voxels_[i] = static_cast<std::uint16_t>((i * 2654435761u) >> 20);
    }
    const SourceLayout& layout() const override { return layout_; }
    std::string name() const override { return "buffer"; }
    void read(int, const VoxelBox& box, std::span<std::byte> out) const override {
        const Dims& d = layout_.dims();
        const std::size_t row = static_cast<std::size_t>(box.hi[0] - box.lo[0]) * 2;
        std::size_t at = 0;
        for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z)
            for (std::int64_t y = box.lo[1]; y < box.hi[1]; ++y, at += row)
                std::memcpy(out.data() + at, voxels_.data() + (z * d.y + y) * d.x + box.lo[0], row);
    }

  private:
    SourceLayout layout_;
    std::vector<std::uint16_t> voxels_;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double read_chunk_by_chunk(const VoxelSource& source) {
    const SourceLevel& level = source.layout().levels.front();
    const auto [cx, cy, cz] = level.chunk;
    std::vector<std::byte> box_bytes;
    const auto start = std::chrono::steady_clock::now();
    for (std::int64_t z = 0; z < level.dims.z; z += cz)
        for (std::int64_t y = 0; y < level.dims.y; y += cy)
            for (std::int64_t x = 0; x < level.dims.x; x += cx) {
                const VoxelBox box{{x, y, z},
                                   {std::min(x + cx, level.dims.x), std::min(y + cy, level.dims.y),
                                    std::min(z + cz, level.dims.z)}};
                box_bytes.resize(static_cast<std::size_t>(box.count()) * 2);
                source.read(0, box, box_bytes);
            }
    return seconds_since(start);
}

void write_file(const std::string& xml, std::int64_t n, int chunk) {
    const BufferSource source(n);
    std::filesystem::remove(xml);
    std::filesystem::remove(bdv_hdf5_path(xml));
    const auto start = std::chrono::steady_clock::now();
    write_bdv(source, xml, {}, {.chunk = chunk});
    const double s = seconds_since(start), mb = static_cast<double>(n * n * n * 2) / 1e6;
    std::printf("write %lld^3 chunk %d: %.2f s, %.0f MB/s\n", static_cast<long long>(n), chunk, s,
                mb / s);
    std::printf("figure bdv_write_%lld_chunk%d_mb_s %.0f MB/s\n", static_cast<long long>(n), chunk,
                mb / s);
}

void read_file(const std::string& xml, const std::string& tag) {
    const auto source = open_hdf5_source(xml);
    const SourceLevel& level = source->layout().levels.front();
    const double s = read_chunk_by_chunk(*source),
                 mb = static_cast<double>(level.dims.count() * 2) / 1e6;
    std::printf("read %s chunk by chunk (%d^3): %.3f s, %.0f MB/s\n", tag.c_str(), level.chunk[0],
                s, mb / s);
    std::printf("figure bdv_read_%s_chunk%d_mb_s %.0f MB/s\n", tag.c_str(), level.chunk[0], mb / s);
}

void build_pyramid(const std::string& input, const std::string& xml) {
    std::filesystem::remove(xml);
    std::filesystem::remove(bdv_hdf5_path(xml));
    const std::shared_ptr<const VoxelSource> source = open_source(input);
    const auto start = std::chrono::steady_clock::now();
    const auto pyramid = ensure_pyramid(source, input, {}, xml);
    const double s = seconds_since(start);
    const auto in = std::filesystem::file_size(input),
               out = std::filesystem::file_size(bdv_hdf5_path(xml));
    std::printf("pyramid of %s: %zu levels in %.2f s, cache %.0f MB (%.1f %% of the input)\n",
                input.c_str(), pyramid->layout().levels.size(), s, static_cast<double>(out) / 1e6,
                100.0 * static_cast<double>(out) / static_cast<double>(in));
    std::printf("figure pyramid_build_s %.2f s\n", s);
    std::printf("figure pyramid_cache_mb %.0f MB\n", static_cast<double>(out) / 1e6);
}

int run(int argc, char** argv) {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "write" && argc == 5)
        write_file(argv[2], std::stoll(argv[3]), std::stoi(argv[4]));
    else if (mode == "read" && argc == 4)
        read_file(argv[2], argv[3]);
    else if (mode == "pyramid" && argc == 4)
        build_pyramid(argv[2], argv[3]);
    else
        throw std::invalid_argument(
            "usage: volpaint-bench-bdv write OUT.xml N CHUNK | read OUT.xml TAG | pyramid IN "
            "CACHE.xml");
    return 0;
}

}  // namespace
}  // namespace volpaint

int main(int argc, char** argv) {
    return volpaint::run_bench_main("volpaint-bench-bdv", volpaint::run, argc, argv);
}
