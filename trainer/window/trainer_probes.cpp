#include "trainer/window/trainer_probes.h"

#include <GL/gl.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <thread>

#include "common/base/png_writer.h"
#include "trainer/window/slicer_view.h"

namespace volpaint {

bool TrainerProbes::exit_due(Clock::time_point now) const {
    return options_.exit_after_seconds > 0 &&
           std::chrono::duration<double>(now - start_).count() >= options_.exit_after_seconds;
}

void TrainerProbes::job_frame(std::optional<double> job_fraction, int width, int height) {
    if (!job_fraction || *job_fraction < 1.0 / 3 || options_.job_screenshot_path.empty() ||
        job_screenshot_written_)
        return;
    write_png(options_.job_screenshot_path, width, height);
    job_screenshot_written_ = true;
}

void TrainerProbes::write_screenshot(int width, int height) const {
    if (options_.screenshot_path.empty()) return;
    write_png(options_.screenshot_path, width, height);
}

void TrainerProbes::write_png(const std::string& path, int width, int height) const {
    const std::size_t row = std::size_t(width) * 3;
    std::vector<std::uint8_t> rgb(row * height), flipped(rgb.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
    for (int y = 0; y < height; ++y)  // GL's rows run bottom-up, PNG's top-down
        std::copy_n(&rgb[std::size_t(height - 1 - y) * row], row, &flipped[std::size_t(y) * row]);
    write_png_rgb(path, width, height, flipped);
}

void TrainerProbes::print_widget(const char* name, ImVec2 centre) {
    if (!options_.print_layout) return;
    ImVec2& printed = printed_widgets_[name];
    if (printed.x == centre.x && printed.y == centre.y) return;
    printed = centre;
    std::printf("layout widget %s %.0f %.0f\n", name, centre.x, centre.y);
    std::fflush(stdout);
}

void TrainerProbes::print_message(const std::string& message) {
    if (!options_.print_layout || message == printed_message_) return;
    printed_message_ = message;
    std::printf("layout message %s\n", message.c_str());
    std::fflush(stdout);
}

void TrainerProbes::print_layout(const std::array<SlicerView, 3>& slicers, const Engine& engine) {
    if (!options_.print_layout) return;
    for (const SlicerView& s : slicers) {
        if (!s.shown) continue;
        ImVec2& printed = printed_layout_[s.axis];
        if (printed.x == s.image_min.x && printed.y == s.image_min.y) continue;
        printed = s.image_min;
        const auto [w, h] = s.extent(engine);
        // turned: the slice's (u, v) run along (screen up, screen right) instead; flips: the
        // index falls to the right / upwards (trainer/window/slice_orientation.h).
        std::printf(
            "layout slicer %d slice %lld image %.1f %.1f %.1f %.1f voxels %lld %lld turned %d "
            "flips %d %d\n",
            s.axis, static_cast<long long>(s.index), s.image_min.x, s.image_min.y, s.image_max.x,
            s.image_max.y, static_cast<long long>(w), static_cast<long long>(h),
            s.frame.right > s.frame.up ? 1 : 0, s.frame.right_flipped ? 1 : 0,
            s.frame.up_flipped ? 1 : 0);
        std::fflush(stdout);
    }
    for (const SlicerView& s : slicers) print_view(s, engine);
}

void TrainerProbes::print_view(const SlicerView& s, const Engine& engine) {
    const auto print_if_changed = [](std::string& printed, const std::string& line) {
        if (line == printed) return;
        printed = line;
        std::printf("%s\n", line.c_str());
        std::fflush(stdout);
    };
    const auto rect = [](const ScreenRect& r) {
        char text[64];
        std::snprintf(text, sizeof text, "%.1f %.1f %.1f %.1f", r.min.x, r.min.y, r.max.x, r.max.y);
        return std::string(text);
    };
    char zoom[96];
    std::snprintf(zoom, sizeof zoom, "layout view %d zoom %.3f pan %.1f %.1f", s.axis, s.zoom,
                  s.pan.x, s.pan.y);
    print_if_changed(printed_views_[s.axis], std::string(zoom) + " pane " + rect(s.pane) +
                                                 " image " + rect({s.image_min, s.image_max}) +
                                                 " classified_pane " + rect(s.classified_pane) +
                                                 " classified_image " + rect(s.classified_image));
    std::string ring = "layout ring " + std::to_string(s.axis) + " none";
    if (s.ring) {
        char text[96];
        std::snprintf(text, sizeof text, "layout ring %d at %.1f %.1f radius %.1f", s.axis,
                      s.ring->x, s.ring->y, s.ring_radius(engine));
        ring = text;
    }
    print_if_changed(printed_rings_[s.axis], ring);
}

void TrainerProbes::record_frame(const FrameTimes& times) {
    if (!options_.frame_log_path.empty()) frames_.push_back(times);
}

void TrainerProbes::slow_down() const {
    if (options_.frame_sleep_ms > 0)
        std::this_thread::sleep_for(std::chrono::milliseconds(options_.frame_sleep_ms));
}

void TrainerProbes::write_frame_log() const {
    if (options_.frame_log_path.empty()) return;
    std::ofstream log(options_.frame_log_path);
    for (const FrameTimes& f : frames_)
        log << f.total_ms << ' ' << f.slicers_ms << ' ' << f.draw_ms << ' ' << f.job_running
            << '\n';
}

}  // namespace volpaint
