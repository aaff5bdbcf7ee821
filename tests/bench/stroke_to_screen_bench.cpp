// Stroke to screen: a stroke painted on the trainer until the renderer shows a network trained
// with it. Everything real and on one machine, as scripts/run.sh runs it: the engine training on
// Colin27 from the bundled brain strokes, its weight server on 127.0.0.1, a renderer client at
// 512^2 on OSMesa with the live path auto picks. A UI thread stands in for the trainer's window:
// 60 times a second it takes new weights and publishes them, and now and then paints one of the
// strokes held back, once the renderer is ready (auto has chosen its live path and drawn a few
// frames on it). The renderer keeps drawing (a new version arrives every frame while the
// network trains); a stroke has reached the screen at the end of the first frame whose weights
// were published after the stroke was handed to the training loop.
// Figures: stroke_to_screen_ms (median over strokes), stroke_to_screen_frames and
// stroke_to_screen_frames_max (latency over the run's median frame time).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "common/paint/strokes.h"
#include "common/volume/volume_io.h"
#include "renderer/live_path.h"
#include "renderer/osmesa_context.h"
#include "renderer/trainer_weight_source.h"
#include "renderer/volume_renderer.h"
#include "trainer/engine/engine.h"
#include "trainer/engine/weight_server.h"

namespace volpaint {
namespace {

using Clock = std::chrono::steady_clock;

struct Options {
    std::string volume, strokes;
    int held_back = 12;  // strokes painted during the measurement, one every `interval`
    double interval_s = 1.5;
    int size = 512;
};

// A stroke handed to the training loop: when, and the engine version at that moment (every
// later version was trained with the stroke).
struct PaintedAt {
    Clock::time_point when;
    std::uint64_t version = 0;
};

struct Frame {
    Clock::time_point end;
    std::uint64_t version = 0;
    double ms = 0;
};

double ms_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// The trainer's side: owns the engine (it is used from one thread) and its server.
struct Shared {
    std::atomic<int> port{0};
    std::atomic<bool> ready{false};  // the renderer: painting may start
    std::atomic<bool> done{false};   // the trainer: every held-back stroke is painted
    std::atomic<bool> stop{false};
    std::mutex m;
    std::vector<PaintedAt> painted;
};

void run_trainer(const Options& o, std::shared_ptr<const Volume> volume,
                 const std::vector<Stroke>& strokes, Shared& shared) {
    Engine engine(std::move(volume), FeatureSpec::paper_scalar(), TrainingOptions{});
    const std::size_t first_held = strokes.size() - std::size_t(o.held_back);
    for (std::size_t i = 0; i < first_held; ++i) engine.paint(strokes[i]);
    engine.start_training();
    protocol::ServerOptions so;
    so.listen = {"127.0.0.1", 0};
    so.log = [](const std::string&) {};
    WeightServer server(engine, so);
    shared.port = server.server().port();
    std::size_t next = first_held;
    auto next_paint = Clock::now();
    while (!shared.stop) {
        const auto now = Clock::now();
        if (!shared.ready) next_paint = now;
        if (shared.ready && next < strokes.size() && now >= next_paint) {
            engine.paint(strokes[next++]);
            engine.status();  // hands the stroke's samples to the loop, as a window frame does
            const std::lock_guard lock(shared.m);
            shared.painted.push_back({Clock::now(), engine.version()});
            next_paint = now + std::chrono::milliseconds(int(o.interval_s * 1000));
            shared.done = next == strokes.size();
        }
        if (engine.refresh_weights()) server.publish(engine);
        std::this_thread::sleep_until(now + std::chrono::milliseconds(16));
    }
    engine.pause_training();
}

std::vector<Frame> run_renderer(const Options& o, std::shared_ptr<const Volume> local,
                                Shared& shared) {
    OsMesaContext context(o.size, o.size);
    VolumeRenderer renderer(context);
    renderer.set_live_path(LivePath::Auto);
    protocol::ClientOptions co;
    co.server = {"127.0.0.1", static_cast<std::uint16_t>(shared.port.load())};
    TrainerWeightSource source(co, std::move(local));
    std::vector<Frame> frames;
    OrbitCamera camera;
    RenderSettings settings;
    // Ends 2 s after the last stroke; gives up after 10 minutes (a renderer that never shows).
    const auto give_up = Clock::now() + std::chrono::minutes(10);
    std::optional<Clock::time_point> until;
    int frames_decided = 0;
    while ((!until || Clock::now() < *until) && Clock::now() < give_up) {
        if (shared.done && !until) until = Clock::now() + std::chrono::seconds(2);
        const auto start = Clock::now();
        if (auto scene = source.poll_scene()) renderer.set_scene(*scene);
        for (const WeightSet& w : source.poll()) renderer.update_weights(w);
        if (!renderer.has_scene()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
            continue;
        }
        renderer.render(camera, settings);
        context.gl().Finish();
        const auto end = Clock::now();
        frames.push_back({end, renderer.weight_version().value_or(0), ms_between(start, end)});
        if (!renderer.live_path_decision().empty() && ++frames_decided == 3) shared.ready = true;
    }
    std::printf("# live path: %s\n", renderer.live_path_decision().c_str());
    return frames;
}

Options parse(int argc, char** argv) {
    Options o;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--volume")) o.volume = argv[i + 1];
        if (!std::strcmp(argv[i], "--strokes")) o.strokes = argv[i + 1];
        if (!std::strcmp(argv[i], "--held-back")) o.held_back = std::stoi(argv[i + 1]);
    }
    if (o.volume.empty() || o.strokes.empty())
        throw std::invalid_argument(
            "usage: volpaint-bench-stroke-to-screen --volume V --strokes S");
    return o;
}

void report(const std::vector<PaintedAt>& painted, const std::vector<Frame>& frames) {
    std::vector<double> latencies, frame_ms, waits;
    const Clock::time_point first_paint = painted.empty() ? Clock::now() : painted.front().when;
    for (const Frame& f : frames)
        if (f.end > first_paint) frame_ms.push_back(f.ms);
    for (const PaintedAt& p : painted) {
        const auto shown = std::find_if(frames.begin(), frames.end(), [&](const Frame& f) {
            return f.end > p.when && f.version > p.version;
        });
        if (shown == frames.end()) continue;
        latencies.push_back(ms_between(p.when, shown->end));
        waits.push_back(latencies.back() - shown->ms);  // until that frame began
    }
    if (latencies.empty()) throw std::runtime_error("no stroke reached the screen");
    const double frame = median(frame_ms);
    std::printf("# %zu strokes, %zu frames meanwhile, median frame %.1f ms\n", latencies.size(),
                frame_ms.size(), frame);
    std::printf("# latencies:");
    for (double l : latencies) std::printf(" %.0f", l);
    std::printf(" ms\n# of which before the frame that showed it began:");
    for (double w : waits) std::printf(" %.0f", w);
    std::printf(" ms\n");
    std::printf("figure stroke_to_screen_ms %.1f ms\n", median(latencies));
    std::printf("figure stroke_to_screen_frames %.2f frames\n", median(latencies) / frame);
    std::printf("figure stroke_to_screen_frames_max %.2f frames\n",
                *std::max_element(latencies.begin(), latencies.end()) / frame);
}

}  // namespace
}  // namespace volpaint

int main(int argc, char** argv) {
    using namespace volpaint;
    try {
        const Options o = parse(argc, argv);
        auto volume = std::make_shared<const Volume>(load_volume(o.volume));
        const StrokeFile file = read_strokes(o.strokes);
        if (int(file.strokes.size()) <= o.held_back)
            throw std::invalid_argument(o.strokes + ": fewer strokes than --held-back");
        Shared shared;
        std::thread trainer(run_trainer, std::cref(o), volume, std::cref(file.strokes),
                            std::ref(shared));
        while (shared.port == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
        const auto frames = run_renderer(o, volume, shared);
        shared.stop = true;
        trainer.join();
        const std::lock_guard lock(shared.m);
        report(shared.painted, frames);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "volpaint-bench-stroke-to-screen: %s\n", e.what());
        return 1;
    }
}
