#pragma once
// What scripts/trainer_window_test.sh and the trainer benchmark read from a windowed run: a quit
// time, a screenshot of the last frame, one line per frame with its milliseconds, and where each
// slicer drew its slice (so xdotool can aim at voxels). Each is off unless its option is set.
#include <array>
#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <imgui.h>

namespace volpaint {

class Engine;
struct SlicerView;

struct ProbeOptions {
    double exit_after_seconds = 0;    // quit after this many seconds (0: never)
    std::string screenshot_path;      // PNG of the last frame, written when quitting
    std::string job_screenshot_path;  // PNG of a frame a third into a background job
    std::string frame_log_path;       // per frame: milliseconds of the frame, the slicers, the draw
    bool print_layout = false;        // print each slicer's image rectangle whenever it moves
    // Sleeps this long each frame: a slow machine's few frames a second, to test that no key
    // tap or drag is lost between frames (0: off).
    int frame_sleep_ms = 0;
};

// The frame log's columns: the whole frame, the three slicers (texture refresh, painting),
// Dear ImGui's draw with the buffer swap, and 1 while a background job (an export) ran.
struct FrameTimes {
    double total_ms, slicers_ms, draw_ms;
    bool job_running = false;
};

class TrainerProbes {
  public:
    using Clock = std::chrono::steady_clock;

    explicit TrainerProbes(ProbeOptions options) : options_(std::move(options)) {}

    void start(Clock::time_point now) { start_ = now; }
    bool exit_due(Clock::time_point now) const;
    // Reads back the current framebuffer (call before the buffer swap).
    void write_screenshot(int width, int height) const;
    // Call each frame before the buffer swap with the running job's progress, if any: writes
    // job_screenshot_path once, on the first frame past a third of the job (its bar moving).
    void job_frame(std::optional<double> job_fraction, int width, int height);
    // Each slicer's image rectangle ("layout slicer"), its panes' views ("layout view": the zoom,
    // the slice pane, the classified pane and its picture) and the suggestion's ring ("layout
    // ring"), each printed whenever it changes.
    void print_layout(const std::array<SlicerView, 3>& slicers, const Engine& engine);
    // The centre of a panel widget a scripted test clicks, printed whenever it moves (the panel
    // grows as features are added; a fixed coordinate in the test would break).
    void print_widget(const char* name, ImVec2 centre);
    // The footer's message, printed whenever it changes: what a scripted test reads back.
    void print_message(const std::string& message);
    void record_frame(const FrameTimes& times);
    void slow_down() const;  // frame_sleep_ms
    void write_frame_log() const;

  private:
    void print_view(const SlicerView& slicer, const Engine& engine);
    void write_png(const std::string& path, int width, int height) const;  // the framebuffer

    ProbeOptions options_;
    Clock::time_point start_ = Clock::now();
    std::vector<FrameTimes> frames_;
    bool job_screenshot_written_ = false;
    std::array<ImVec2, 3> printed_layout_{};
    std::array<std::string, 3> printed_views_, printed_rings_;
    std::map<std::string, ImVec2> printed_widgets_;
    std::string printed_message_;
};

}  // namespace volpaint
