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

namespace volpaint {

namespace {
// Applies what the source has new; a new scene is logged, so runs show every scene change.
bool take_news(VolumeRenderer& renderer, WeightSource& source, std::ostream& log) {
    if (auto scene = source.poll_scene()) {
        renderer.set_scene(*scene);
        log << "scene: " << scene->materials.size() << " material(s):";
        for (const auto& m : scene->materials)
            log << ' ' << m.style.name << (m.kind == MaterialKind::Live ? " (live)" : " (baked)");
        log << '\n';
    }
    bool uploaded = false;
    for (const WeightSet& w : source.poll()) uploaded |= renderer.update_weights(w);
    if (const std::string event = source.take_event(); !event.empty()) log << event << '\n';
    return uploaded;
}

std::string frame_name(const std::string& prefix, int frame) {
    char number[16];
    std::snprintf(number, sizeof number, "_%04d.png", frame);
    return prefix + number;
}

std::string overlay_line(double ms, const VolumeRenderer& r, const WeightSource& s) {
    std::ostringstream line;
    line.precision(3);
    line << "volpaint  " << 1000.0 / std::max(ms, 1e-3) << " fps  weights v";
    if (r.weight_version())
        line << *r.weight_version();
    else
        line << "-";
    line << "  " << s.state();
    return line.str();
}
}  // namespace

std::vector<FrameRecord> run_frame_loop(GlContext& context, VolumeRenderer& renderer,
                                        WeightSource& source, FrameLoopOptions o,
                                        std::ostream& log) {
    std::vector<FrameRecord> records;
    std::optional<TextOverlay> overlay;
    if (o.overlay) overlay.emplace(context.gl());
    double last_ms = 0;
    const float rest_step = o.settings.step_voxels;
    auto next_frame = std::chrono::steady_clock::now();
    for (int frame = 0; o.frames < 0 || frame < o.frames; ++frame) {
        std::this_thread::sleep_until(next_frame);
        next_frame +=
            std::chrono::microseconds(static_cast<std::int64_t>(o.frame_interval_ms * 1000));
        if (!context.poll_events()) break;
        const InputDelta input = context.take_input();
        o.camera.apply(input);
        o.settings.step_voxels =
            interactive_step(rest_step, o.settings.step_voxels, input.any(), last_ms, o.budget_ms);
        FrameRecord record;
        record.uploaded = take_news(renderer, source, log);
        const auto start = std::chrono::steady_clock::now();
        if (renderer.has_scene()) {
            renderer.render(o.camera, o.settings);
        } else {  // nothing from the trainer yet: show the background
            const auto& gl = context.gl();
            gl.ClearColor(o.settings.background.r, o.settings.background.g, o.settings.background.b,
                          1);
            gl.Clear(GL_COLOR_BUFFER_BIT);
        }
        context.gl().Finish();
        record.ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        record.weight_version = renderer.weight_version().value_or(0);
        last_ms = record.ms;
        const std::string line = overlay_line(record.ms, renderer, source);
        if (overlay) overlay->draw(line, context.width(), context.height());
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
    return records;
}

}  // namespace volpaint
