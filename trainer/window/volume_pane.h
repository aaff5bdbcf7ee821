#pragma once
// The trainer's 3-D view: a column right of the slicers showing the live classification ray cast
// by the renderer library (trainer/window/pane_renderer.h) into a texture of the window's own GL
// context, its weights taken from the engine as it publishes them (no TCP inside one process).
// Left-drag orbits, the wheel zooms, right-drag moves the cut plane, as in volpaint-renderer.
// --3d-view auto shows it only while its frames fit painting's 30 fps; the panel's checkbox
// shows or hides it, and says why it went off.
#include <chrono>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include <imgui.h>

#include "trainer/window/pane_mode.h"

namespace volpaint {

class Engine;
class PaneRenderer;
struct InputDelta;

class VolumePane {
  public:
    // Nothing is made in GL until the pane is first shown.
    explicit VolumePane(PaneMode mode);
    ~VolumePane();
    VolumePane(const VolumePane&) = delete;
    VolumePane& operator=(const VolumePane&) = delete;

    // The engine's weights or scene changed (cheap: taken when the pane next draws).
    void follow() { engine_changed_ = true; }
    // The panel's row: the checkbox, and why the pane is off when it is.
    void checkbox();
    // The width of the column the pane takes at the window's right (0 while hidden).
    float width(ImVec2 screen) const;
    // The pane's own window in that column, below `top` (the menu bar).
    void draw(const Engine& engine, ImVec2 screen, float top);

  private:
    using Clock = std::chrono::steady_clock;
    static float column_width(ImVec2 screen);
    bool ensure_renderer();
    void fail(const std::exception& e);
    void trial_frame(ImVec2 size);
    void follow_if_due(const Engine& engine);
    void turn_off(const std::string& reason, const std::string& summary);
    void image(ImVec2 size);
    InputDelta pointer_input() const;
    void controls();
    void draw_frame(bool moved, ImVec2 size);
    void adapt_scale();
    void judge_frame(double ms);

    bool shown_;
    std::string reason_;   // why it is off, in full (the tooltip, the log)
    std::string summary_;  // the same in a few words, beside the checkbox
    std::unique_ptr<PaneRenderer> renderer_;
    bool engine_changed_ = true;
    bool controls_moved_ = false;
    double rows_debt_ms_ = 0;  // what the last rows took over the budget, paid back in frames
    float scale_ = 1;  // of the image drawn to the pane's size: 1/2 on a slow GL   // a button
                       // moved the view or a cut after the image drew
    std::vector<double> trial_ms_;  // auto: the first frames' times, until it decides
    bool trial_done_;
    Clock::time_point last_follow_{};  // when the engine's weights were last taken
};

}  // namespace volpaint
