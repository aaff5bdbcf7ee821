// Trainer figures on Colin27: stroke-to-publish latency (a stroke painted while training runs,
// until the protocol server holds weights trained on it), training steps per second with about
// 5 000 samples, and the cost of an autosave.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <vector>

#include "common/paint/strokes.h"
#include "common/session/session.h"
#include "common/volume/volume_io.h"
#include "trainer/engine.h"
#include "trainer/weight_server.h"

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

}  // namespace

int main(int argc, char** argv) {
    const std::string volume_path = argc > 1 ? argv[1] : "/usr/share/mricron/templates/ch2.nii.gz";
    const std::string strokes_path =
        argc > 2 ? argv[2]
                 : std::string(VOLPAINT_SOURCE_DIR) + "/scripts/strokes/colin27_brain.json";
    auto volume = std::make_shared<const Volume>(load_volume(volume_path));
    Engine engine(volume, FeatureSpec::paper_scalar(), TrainingOptions{});
    const StrokeFile strokes = read_strokes(strokes_path);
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
