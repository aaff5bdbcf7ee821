#include "renderer/frame_loop.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <sstream>
#include <thread>

#include "common/base/png_writer.h"
#include "renderer/interactive_step.h"
#include "renderer/text_overlay.h"
#include "renderer/view_controls.h"

namespace volpaint {

namespace {
using Clock = std::chrono::steady_clock;

struct News {
    bool uploaded = false;                   // new weights reached the renderer
    std::optional<Clock::time_point> scene;  // a new scene, asked for at this time
};

// Applies what the source has new; a new scene is logged, so runs show every scene change.
News take_news(VolumeRenderer& renderer, WeightSource& source, std::ostream& log) {
    News news;
    const auto asked = Clock::now();
    if (auto scene = source.poll_scene()) {
        news.scene = asked;
        renderer.set_scene(*scene);
        log << "scene: " << scene->materials.size() << " material(s):";
        for (const auto& m : scene->materials)
            log << ' ' << m.style.name << (m.kind == MaterialKind::Live ? " (live)" : " (baked)");
        log << '\n';
    }
    for (const WeightSet& w : source.poll()) news.uploaded |= renderer.update_weights(w);
    if (const std::string event = source.take_event(); !event.empty()) log << event << '\n';
    return news;
}

double seconds_since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string frame_name(const std::string& prefix, int frame) {
    char number[16];
    std::snprintf(number, sizeof number, "_%04d.png", frame);
    return prefix + number;
}

std::string overlay_line(double ms, const VolumeRenderer& r, const WeightSource& s, bool hint) {
    std::ostringstream line;
    line.precision(3);
    line << "volpaint  ";
    if (r.has_scene()) line << 1000.0 / std::max(ms, 1e-3) << " fps  ";  // clearing is no frame
    line << "weights v";
    if (r.weight_version())
        line << *r.weight_version();
    else
        line << "-";
    if (r.has_scene() && r.weight_version()) line << "  live: " << to_string(r.live_path());
    line << "  " << s.state();
    if (hint) line << "  h: help";
    return line.str();
}

void draw_frame(GlContext& context, VolumeRenderer& renderer, const FrameLoopOptions& o) {
    if (renderer.has_scene()) {
        renderer.render(o.camera, o.settings);
        return;
    }
    const auto& gl = context.gl();  // nothing from the trainer yet: the background
    gl.ClearColor(o.settings.background.r, o.settings.background.g, o.settings.background.b, 1);
    gl.Clear(GL_COLOR_BUFFER_BIT);
}

void draw_overlay(TextOverlay& overlay, const std::string& line, const GlContext& context,
                  const VolumeRenderer& renderer, const WeightSource& source,
                  const ViewState& view) {
    const int w = context.width(), h = context.height();
    overlay.draw(line, w, h);
    if (!renderer.has_scene())
        overlay.draw_panel(waiting_lines(source.state()), w, h, PanelPlace::Centre);
    if (view.help) overlay.draw_panel(help_lines(), w, h, PanelPlace::BelowStatus);
}
}  // namespace

std::vector<std::string> waiting_lines(const std::string& state) {
    std::vector<std::string> lines{"waiting for the first scene"};
    const auto paren = state.find(" (");
    const std::string head = state.substr(0, paren);
    for (std::size_t from = 0;;) {
        const auto comma = head.find(", ", from);
        lines.push_back(head.substr(from, comma - from));
        if (comma == std::string::npos) break;
        from = comma + 2;
    }
    if (paren != std::string::npos) {
        std::string reason = state.substr(paren + 2);
        if (reason.ends_with(')')) reason.pop_back();
        lines.push_back(reason);
    }
    return lines;
}

std::vector<FrameRecord> run_frame_loop(GlContext& context, VolumeRenderer& renderer,
                                        WeightSource& source, FrameLoopOptions o,
                                        std::ostream& log) {
    std::vector<FrameRecord> records;
    std::optional<TextOverlay> overlay;
    if (o.overlay) overlay.emplace(context.gl());
    double last_ms = 0;
    const float rest_step = o.settings.step_voxels;
    const OrbitCamera home = o.camera;
    ViewState view{.camera = o.camera, .cuts = o.settings.cuts};
    auto next_frame = std::chrono::steady_clock::now();
    bool decided = false;  // the live path's choice is logged once
    // A time point and a flag, not an optional: GCC 12 warns of an optional time_point here.
    bool timing_first_frame = o.volume_arrived.has_value();
    Clock::time_point scene_since = o.volume_arrived.value_or(Clock::time_point{});
    for (int frame = 0; o.frames < 0 || frame < o.frames; ++frame) {
        std::this_thread::sleep_until(next_frame);
        next_frame +=
            std::chrono::microseconds(static_cast<std::int64_t>(o.frame_interval_ms * 1000));
        if (!context.poll_events()) break;
        const InputDelta input = context.take_input();
        apply_input(input, home, view);
        if (view.quit) break;
        if (o.turn_deg != 0) view.camera.azimuth_deg += o.turn_deg;
        o.camera = view.camera;
        o.settings.cuts = active_cuts(view);
        FrameRecord record;
        const News news = take_news(renderer, source, log);
        record.uploaded = news.uploaded;
        if (news.scene) {
            scene_since = *news.scene;
            timing_first_frame = true;
        }
        // Progressive refinement in a window: coarser steps while the view moves or weights
        // keep arriving (training), full quality on the first frame at rest. Off-screen runs
        // write every frame at the quality asked for.
        const bool refining =
            moves_view(input) || o.turn_deg != 0 || (record.uploaded && o.frames < 0);
        o.settings.step_voxels =
            interactive_step(rest_step, o.settings.step_voxels, refining, last_ms, o.budget_ms);
        const auto start = std::chrono::steady_clock::now();
        draw_frame(context, renderer, o);
        context.gl().Finish();
        record.ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        record.weight_version = renderer.weight_version().value_or(0);
        if (timing_first_frame && renderer.has_scene()) {
            log << "first frame " << seconds_since(scene_since) << " s after the volume arrived\n";
            if (const BrickedVolume* b = renderer.bricks()) log << brick_summary(*b) << "\n";
            timing_first_frame = false;
        }
        if (!decided) {
            decided = !renderer.live_path_decision().empty();
            if (decided) log << "live path: " << renderer.live_path_decision() << "\n";
        }
        last_ms = record.ms;
        const std::string line = overlay_line(record.ms, renderer, source, o.help_hint);
        if (overlay) draw_overlay(*overlay, line, context, renderer, source, view);
        if (!o.out_prefix.empty())
            write_png_rgb(frame_name(o.out_prefix, frame), context.width(), context.height(),
                          renderer.read_rgb());
        context.present();
        if (o.frames < 0) {
            context.set_title(line);
        } else {
            log << "frame " << frame << " " << record.ms << " ms  " << line << "\n";
        }
        records.push_back(record);
    }
    if (const BrickedVolume* b = renderer.bricks(); b && o.frames >= 0)
        log << "at the end: " << brick_summary(*b) << "\n";
    return records;
}

}  // namespace volpaint
