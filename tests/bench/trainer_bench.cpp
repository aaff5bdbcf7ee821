// Trainer figures on Colin27: stroke-to-publish latency (a stroke painted while training runs,
// until the protocol server holds weights trained on it), training steps per second with about
// 5 000 samples, the cost of an autosave, and the cost of painting many strokes: 10 000 random
// disks on Colin27, and the 102 brain strokes on Colin27 resampled to 512^3; and the probability
// export: Colin27 and 512^3, as .nii.gz and as .nii.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include "common/paint/strokes.h"
#include "common/session/session.h"
#include "common/volume/volume_io.h"
#include "trainer/batch/exports.h"
#include "trainer/engine/engine.h"
#include "trainer/engine/weight_server.h"

namespace {

using Clock = std::chrono::steady_clock;
using namespace volpaint;

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0 : v[v.size() / 2];
}

double ms_since(Clock::time_point t) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

double seconds_since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

// Seconds to paint `strokes` one by one (each its own undo action, as a stroke file applies) until
// the training loop holds their samples; infinity when it takes longer than `limit_s` (painting
// that rescanned the volume for each stroke would need minutes for 10 000).
double paint_seconds(Engine& engine, const std::vector<Stroke>& strokes, double limit_s) {
    const auto start = Clock::now();
    const std::clock_t cpu_start = std::clock();  // the VM's load inflates wall time
    for (std::size_t i = 0; i < strokes.size(); ++i) {
        engine.paint(strokes[i]);
        if (seconds_since(start) > limit_s) {
            std::printf("stopped after %.0f s at stroke %zu of %zu\n", limit_s, i + 1,
                        strokes.size());
            return std::numeric_limits<double>::infinity();
        }
    }
    const double painted_s = seconds_since(start);
    engine.pause_training();  // returns once the loop has taken the samples
    const std::size_t samples = engine.status().samples;
    const double s = seconds_since(start);
    std::printf(
        "%zu strokes, %zu samples: %.3f s (%.3f s painting, the rest handing over; %.3f s of "
        "processor time)\n",
        strokes.size(), samples, s, painted_s, double(std::clock() - cpu_start) / CLOCKS_PER_SEC);
    return s;
}

// 10 000 disks of radius 1..4 at seeded random places inside Colin27, material and background
// alternating, on all three axes.
std::vector<Stroke> random_strokes(Dims d, int count) {
    std::mt19937_64 rng(15);
    const std::int64_t extent[3] = {d.x, d.y, d.z};
    std::vector<Stroke> out;
    for (int i = 0; i < count; ++i) {
        Stroke s{.axis = i % 3,
                 .radius = double(1 + rng() % 4),
                 .paint = i % 2 ? Paint::Background : Paint::Material};
        for (int k = 0; k < 3; ++k) s.center[k] = static_cast<std::int64_t>(rng() % extent[k]);
        out.push_back(s);
    }
    return out;
}

// Colin27 resampled (nearest neighbour) to 512^3, and its brain strokes scaled with it.
std::shared_ptr<const Volume> resampled(const Volume& v, std::int64_t n) {
    auto out = std::make_shared<Volume>(Dims{n, n, n}, 1);
    const Dims d = v.dims();
    for (std::int64_t z = 0; z < n; ++z)
        for (std::int64_t y = 0; y < n; ++y)
            for (std::int64_t x = 0; x < n; ++x)
                out->at(x, y, z) = v.at(x * d.x / n, y * d.y / n, z * d.z / n);
    return out;
}

std::vector<Stroke> scaled(std::vector<Stroke> strokes, Dims from, std::int64_t n) {
    const std::int64_t extent[3] = {from.x, from.y, from.z};
    for (Stroke& s : strokes) {
        for (int k = 0; k < 3; ++k) s.center[k] = s.center[k] * n / extent[k];
        s.radius *= double(n) / double(extent[(s.axis + 1) % 3]);
    }
    return strokes;
}

void paint_figures(const std::shared_ptr<const Volume>& colin, const StrokeFile& brain) {
    {
        Engine engine(colin, FeatureSpec::paper_scalar(), TrainingOptions{});
        const double s = paint_seconds(engine, random_strokes(colin->dims(), 10000), 60);
        std::printf("figure paint_10000_strokes_colin27_s %.3f s\n", s);
    }
    constexpr std::int64_t n = 512;
    auto big = resampled(*colin, n);
    Engine engine(big, FeatureSpec::paper_scalar(), TrainingOptions{});
    const double s = paint_seconds(engine, scaled(brain.strokes, colin->dims(), n), 60);
    std::printf("figure paint_102_strokes_512cubed_s %.3f s\n", s);
}

// Trains the live material until it has weights, so that it can be exported.
void train_briefly(Engine& engine) {
    engine.start_training();
    engine.wait_for_new_weights(0, std::chrono::seconds(30));
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    engine.pause_training();
    engine.refresh_weights();
}

struct ExportTime {
    double wall_s, processor_s;  // processor: every thread's, which the VM's load does not inflate
};

// The whole export as the window and --export-probability run it (classification, encoding,
// compression, the atomic write), with the classification alone beside it.
ExportTime export_time(const Engine& engine, const std::string& name,
                       const std::string& extension) {
    const auto path = std::filesystem::temp_directory_path() / ("volpaint-bench-p" + extension);
    const auto classify_start = Clock::now();
    engine.classify_volume(0);
    const double classify_s = seconds_since(classify_start);
    const auto start = Clock::now();
    const std::clock_t cpu_start = std::clock();
    export_probabilities(export_source(engine), path.string());
    const ExportTime t{seconds_since(start), double(std::clock() - cpu_start) / CLOCKS_PER_SEC};
    std::printf(
        "export %s%s: %.3f s (classification alone %.3f s; %.3f s of processor time), %ju "
        "bytes\n",
        name.c_str(), extension.c_str(), t.wall_s, classify_s, t.processor_s,
        static_cast<std::uintmax_t>(std::filesystem::file_size(path)));
    std::filesystem::remove(path);
    return t;
}

void print_export_figures(const std::string& name, const ExportTime& t) {
    std::printf("figure %s_s %.3f s\n", name.c_str(), t.wall_s);
    std::printf("figure %s_cpu_s %.3f s\n", name.c_str(), t.processor_s);
}

void export_figures(const std::shared_ptr<const Volume>& colin, const StrokeFile& brain) {
    {
        Engine engine(colin, FeatureSpec::paper_scalar(), TrainingOptions{});
        for (const Stroke& s : brain.strokes) engine.paint(s);
        train_briefly(engine);
        print_export_figures("export_probability_colin27",
                             export_time(engine, "colin27", ".nii.gz"));
    }
    constexpr std::int64_t n = 512;
    Engine engine(resampled(*colin, n), FeatureSpec::paper_scalar(), TrainingOptions{});
    for (const Stroke& s : scaled(brain.strokes, colin->dims(), n)) engine.paint(s);
    train_briefly(engine);
    print_export_figures("export_probability_512cubed", export_time(engine, "512^3", ".nii.gz"));
    print_export_figures("export_probability_512cubed_uncompressed",
                         export_time(engine, "512^3", ".nii"));
}

}  // namespace

int main(int argc, char** argv) {
    const std::string volume_path = argc > 1 ? argv[1] : "/usr/share/mricron/templates/ch2.nii.gz";
    const std::string strokes_path =
        argc > 2 ? argv[2]
                 : std::string(VOLPAINT_SOURCE_DIR) + "/scripts/strokes/colin27_brain.json";
    auto volume = std::make_shared<const Volume>(load_volume(volume_path));
    const StrokeFile strokes = read_strokes(strokes_path);
    const std::string only = argc > 3 ? argv[3] : "";
    if (only != "export-only") paint_figures(volume, strokes);
    if (only != "paint-only") export_figures(volume, strokes);
    if (!only.empty()) return 0;
    Engine engine(volume, FeatureSpec::paper_scalar(), TrainingOptions{});
    for (const Stroke& s : strokes.strokes) engine.paint(s);
    // The load: about 5 000 samples. Repeat the strokes on neighbouring slices until then.
    const auto painted = [&engine] {
        return engine.live().paint.count(Paint::Material) +
               engine.live().paint.count(Paint::Background);
    };
    for (std::int64_t shift = 2; painted() < 5000 && shift < 40; shift += 2)
        for (Stroke s : strokes.strokes) {
            s.center[s.axis] += shift;
            engine.paint(s);
        }
    protocol::ServerOptions server_options;
    server_options.listen.port = 0;
    server_options.log = [](const std::string&) {};
    WeightServer server(engine, server_options);
    engine.start_training();
    engine.wait_for_new_weights(0, std::chrono::seconds(5));

    // Steps per second with the brain strokes' samples.
    const auto s0 = engine.status();
    const auto t0 = Clock::now();
    std::this_thread::sleep_for(std::chrono::seconds(2));
    const auto s1 = engine.status();
    const double steps_per_s = double(s1.steps - s0.steps) / (ms_since(t0) / 1000);
    std::printf("samples %zu, batch %d: %.0f steps/s, %.0f samples/s\n", s1.samples,
                engine.options().batch_size, steps_per_s,
                steps_per_s * engine.options().batch_size);

    // Stroke to publish: paint, then wait until the server has published a newer version.
    std::vector<double> latency;
    for (int i = 0; i < 40; ++i) {
        engine.refresh_weights();
        const std::uint64_t before = engine.version();
        const auto start = Clock::now();
        const std::int64_t x = 70 + (i % 8) * 5;
        engine.paint(
            Stroke{.axis = 2, .center = {x, 108, 95}, .radius = 3, .paint = Paint::Material});
        // The first snapshot taken after the new samples: the loop hands samples over between
        // steps.
        while (true) {
            engine.refresh_weights();
            if (engine.version() > before) break;
            std::this_thread::sleep_for(std::chrono::microseconds(200));
        }
        server.publish(engine);
        latency.push_back(ms_since(start));
        engine.undo();
    }

    // Autosave: the whole session, written atomically.
    const auto path = std::filesystem::temp_directory_path() / "volpaint-bench-session.vps";
    std::vector<double> save_ms;
    for (int i = 0; i < 10; ++i) {
        const auto start = Clock::now();
        save_session(path.string(), engine.to_session(volume_path, "bench"));
        save_ms.push_back(ms_since(start));
    }
    const auto bytes = std::filesystem::file_size(path);
    std::filesystem::remove(path);
    engine.pause_training();

    std::printf("figure stroke_to_publish_ms %.1f ms\n", median(latency));
    std::printf("figure stroke_to_publish_ms_max %.1f ms\n",
                *std::max_element(latency.begin(), latency.end()));
    std::printf("figure training_steps_per_s %.0f steps/s\n", steps_per_s);
    std::printf("figure autosave_ms %.2f ms\n", median(save_ms));
    std::printf("autosave file: %ju bytes\n", static_cast<std::uintmax_t>(bytes));
    return 0;
}
