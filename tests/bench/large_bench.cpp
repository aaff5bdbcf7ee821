// The big volumes of `scripts/bench.sh large`, made once into the bench's cache folder: a volume
// (Colin27) resampled trilinearly to N^3 over the same field of view, scaled to uint16 with a
// deterministic per-voxel texture noise (so bricks do not compress to nothing), written as an
// uncompressed NIfTI a slab at a time (a 2048^3 uint16 volume is 16 GiB: never held whole), and
// its stroke files scaled with it.
//
//   volpaint-bench-large --make-volume IN.nii.gz --size N --out OUT.nii
//   volpaint-bench-large --scale-strokes IN.json --from IN.nii.gz --size N --out OUT.json
//
// And a trainer's serving of a volume too big to hold, for the renderer's figures
// (scripts/bench_large_renderer.sh): the file's pyramid as a source (set_source, no set_volume),
// a SCENE naming it (dims, spacing and type of level 0, hash == the source's id), the weights.
//
//   volpaint-bench-large --serve-source FILE.xml --weights W.json --port P [--seconds S]
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "common/base/parallel_slabs.h"
#include "common/session/weight_set_io.h"
#include "common/volume/open_source.h"
#include "common/volume/volume_hash.h"
#include "common/volume/volume_io.h"
#include "protocol/server.h"
#include "tests/bench/bench_main.h"

namespace volpaint {
namespace {

// Where output voxel i of n samples an axis of m input voxels (the same field of view, voxel
// centres), as the lower input voxel and the weight of the upper one.
struct AxisSample {
    std::int64_t lo = 0, hi = 0;
    float w = 0;
};

std::vector<AxisSample> axis_samples(std::int64_t m, std::int64_t n) {
    std::vector<AxisSample> out(static_cast<std::size_t>(n));
    for (std::int64_t i = 0; i < n; ++i) {
        const double at = std::clamp((i + 0.5) * double(m) / double(n) - 0.5, 0.0, double(m - 1));
        const auto lo = static_cast<std::int64_t>(std::floor(at));
        out[std::size_t(i)] = {lo, std::min(lo + 1, m - 1), static_cast<float>(at - lo)};
    }
    return out;
}

// A deterministic noise in [-1, 1) per voxel (splitmix64 of its index).
float texture_noise(std::uint64_t index) {
    std::uint64_t z = index + 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    z ^= z >> 31;
    return static_cast<float>(z >> 40) / float(1 << 23) - 1.0f;
}

constexpr float kValueScale = 100.0f;  // uint8 MRI values reach 25,500 of uint16's range
constexpr float kNoiseAmplitude = 400.0f;

// Fills planes [first, last) of the resampled volume.
void resampled_planes(const Volume& in, Dims out_dims, std::int64_t first, std::int64_t last,
                      std::span<float> out) {
    const auto sx = axis_samples(in.dims().x, out_dims.x),
               sy = axis_samples(in.dims().y, out_dims.y),
               sz = axis_samples(in.dims().z, out_dims.z);
    const std::int64_t plane = out_dims.x * out_dims.y;
    for_each_slab(last - first, 0, [&](std::int64_t b, std::int64_t e) {
        std::vector<float> mixed(static_cast<std::size_t>(in.dims().x * in.dims().y));
        for (std::int64_t z = first + b; z < first + e; ++z) {
            const AxisSample& s = sz[std::size_t(z)];
            for (std::int64_t y = 0; y < in.dims().y; ++y)
                for (std::int64_t x = 0; x < in.dims().x; ++x)
                    mixed[std::size_t(y * in.dims().x + x)] =
                        in.at(x, y, s.lo) * (1 - s.w) + in.at(x, y, s.hi) * s.w;
            float* dst = out.data() + (z - first) * plane;
            for (std::int64_t y = 0; y < out_dims.y; ++y) {
                const AxisSample& t = sy[std::size_t(y)];
                const float* r0 = mixed.data() + t.lo * in.dims().x;
                const float* r1 = mixed.data() + t.hi * in.dims().x;
                for (std::int64_t x = 0; x < out_dims.x; ++x) {
                    const AxisSample& u = sx[std::size_t(x)];
                    const float a = r0[u.lo] * (1 - u.w) + r0[u.hi] * u.w;
                    const float c = r1[u.lo] * (1 - u.w) + r1[u.hi] * u.w;
                    const float v = a * (1 - t.w) + c * t.w;
                    const std::uint64_t index =
                        std::uint64_t((z * out_dims.y + y) * out_dims.x + x);
                    dst[y * out_dims.x + x] =
                        v * kValueScale + kNoiseAmplitude * texture_noise(index);
                }
            }
        }
    });
}

void make_volume(const std::string& in_path, std::int64_t n, const std::string& out_path) {
    const Volume in = load_volume(in_path);
    FloatPlanes planes;
    planes.dims = {n, n, n};
    const Spacing s = in.spacing();
    planes.spacing = {s.x * float(in.dims().x) / float(n), s.y * float(in.dims().y) / float(n),
                      s.z * float(in.dims().z) / float(n)};
    planes.orientation = in.orientation;
    const std::array<double, 3> factor{double(in.dims().x) / n, double(in.dims().y) / n,
                                       double(in.dims().z) / n};
    for (auto& row : planes.orientation.srow)
        for (int c = 0; c < 3; ++c) row[c] = static_cast<float>(row[c] * factor[c]);
    planes.datatype = DataType::UInt16;
    planes.planes = [&](std::int64_t first, std::int64_t last, std::span<float> out) {
        resampled_planes(in, planes.dims, first, last, out);
    };
    int last_percent = -1;
    write_nifti(out_path, planes, [&](double fraction) {
        const int percent = static_cast<int>(fraction * 100);
        if (percent / 10 != last_percent / 10)
            std::fprintf(stderr, "  %s: %d%%\n", out_path.c_str(), percent);
        last_percent = percent;
    });
}

// Stroke centres and radii follow the resampled grid (voxel centres map as in axis_samples).
void scale_strokes(const std::string& in_path, const std::string& volume_path, std::int64_t n,
                   const std::string& out_path) {
    const Volume in = load_volume(volume_path);
    const std::array<double, 3> dims{double(in.dims().x), double(in.dims().y), double(in.dims().z)};
    std::ifstream file(in_path);
    nlohmann::json strokes = nlohmann::json::parse(file);
    for (auto& stroke : strokes.at("strokes")) {
        auto& centre = stroke.at("center");
        for (int a = 0; a < 3; ++a) {
            const double c = centre[a].get<double>();
            centre[a] = static_cast<std::int64_t>(std::llround((c + 0.5) * n / dims[a] - 0.5));
        }
        const double mean_factor = n * 3.0 / (dims[0] + dims[1] + dims[2]);
        stroke["radius"] = std::max<std::int64_t>(
            1, std::llround(stroke.at("radius").get<double>() * mean_factor));
    }
    strokes["volume"] = std::filesystem::path(out_path).stem().string() + ".nii";
    std::ofstream(out_path) << strokes.dump(1) << "\n";
}

// An id for the file's voxels: its path and size (a trainer may choose any id, as long as
// another content gets another one).
std::uint64_t source_id(const std::string& path) {
    const std::string key = std::filesystem::absolute(path).string() + ":" +
                            std::to_string(std::filesystem::file_size(path));
    return xxh64(std::span(reinterpret_cast<const std::uint8_t*>(key.data()), key.size()));
}

protocol::Scene scene_for(const SourceLayout& layout, std::uint64_t id, const WeightFile& w) {
    protocol::Scene scene;
    scene.version = 1;
    scene.volume = {layout.dims(), layout.spacing, layout.channels, to_string(layout.type), id};
    scene.spec = w.spec.value_or(FeatureSpec::paper_scalar());
    for (std::size_t i = 0; i < w.weight_sets.size(); ++i)
        scene.materials.push_back({.id = w.weight_sets[i].material_id,
                                   .style = i < w.styles.size() ? w.styles[i] : MaterialStyle{},
                                   .frozen = i + 1 < w.weight_sets.size(),  // the last one live
                                   .hidden = w.weight_sets[i].hidden});
    return scene;
}

void serve_source(const std::string& path, const std::string& weights, int port, double seconds) {
    std::shared_ptr<const VoxelSource> source = open_cached_source(path);
    const WeightFile w = load_weights_json(weights);
    protocol::ServerOptions options;
    options.listen = {"127.0.0.1", std::uint16_t(port)};
    protocol::Server server(options);
    const std::uint64_t id = source_id(path);
    server.set_source(source, id);
    server.set_scene(scene_for(source->layout(), id, w));
    server.publish(w.weight_sets);
    std::fprintf(stderr, "serving %s (%s) on %s\n", path.c_str(),
                 to_string(source->layout().dims()).c_str(), server.listen_address().c_str());
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    const auto st = server.stats();
    std::fprintf(stderr, "served %llu bricks, %.1f MiB\n", (unsigned long long)st.bricks_sent,
                 double(st.brick_bytes_sent) / double(1 << 20));
}

int run(int argc, char** argv) {
    CLI::App app{"The big volumes of scripts/bench.sh large"};
    std::string make, strokes, from, out, serve, weights;
    std::int64_t size = 1024;
    int port = 0;
    double seconds = 600;
    app.add_option("--serve-source", serve, "file to serve brick by brick (a trainer's part)");
    app.add_option("--weights", weights, "weights file served with it");
    app.add_option("--port", port, "port on 127.0.0.1")->check(CLI::Range(0, 65535));
    app.add_option("--seconds", seconds, "how long to serve");
    app.add_option("--make-volume", make, "volume to resample");
    app.add_option("--scale-strokes", strokes, "stroke file to scale");
    app.add_option("--from", from, "the volume the stroke file was painted on");
    app.add_option("--size", size, "edge of the resampled cube")->check(CLI::Range(2, 8192));
    app.add_option("--out", out, "output file");
    CLI11_PARSE(app, argc, argv);
    if (!serve.empty()) {
        if (weights.empty()) throw std::invalid_argument("--serve-source needs --weights");
        serve_source(serve, weights, port, seconds);
        return 0;
    }
    if (out.empty()) throw std::invalid_argument("--out is required");
    if (!make.empty()) make_volume(make, size, out);
    if (!strokes.empty()) scale_strokes(strokes, from, size, out);
    return 0;
}

}  // namespace
}  // namespace volpaint

int main(int argc, char** argv) {
    return volpaint::run_bench_main("volpaint-bench-large", volpaint::run, argc, argv);
}
