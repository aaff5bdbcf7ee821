#include "trainer/window/volume_pane.h"

#define GLFW_INCLUDE_NONE  // GL comes from renderer/gl_functions.h
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <utility>

#include "renderer/view_input.h"
#include "trainer/window/pane_renderer.h"

namespace volpaint {

namespace {

constexpr double kFrameBudgetMs = 33;    // 30 fps: what painting needs to feel live
constexpr std::size_t kTrialFrames = 5;  // one more: the first pays the driver's compile
// Weights arrive up to fifty times a second; ten redraws a second look live (as the slicers).
constexpr auto kWeightsInterval = std::chrono::milliseconds(100);
constexpr double kRowsBudgetMs = 12;  // of a UI frame on average, for rows of a frame
constexpr double kHalfSizeAboveMs = 4 * kFrameBudgetMs;  // a whole frame at rest, full size

double median(std::vector<double> values) {
    std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(values.size() / 2),
                     values.end());
    return values[values.size() / 2];
}

// The renderer's keys that mean the same in the trainer: [ ] size the brush here, and h, ? and
// Esc belong to the trainer's own help.
bool pane_key(ViewKey key) {
    return key != ViewKey::ToggleHelp && key != ViewKey::Quit && key != ViewKey::FirstCutForward &&
           key != ViewKey::FirstCutBack;
}

}  // namespace

VolumePane::VolumePane(PaneMode mode)
    : shown_(mode != PaneMode::Off), trial_done_(mode != PaneMode::Auto) {
    if (mode == PaneMode::Off) {
        reason_ = "3-D view off (--3d-view off); tick to show it";
        summary_ = "off (--3d-view off)";
    }
}

VolumePane::~VolumePane() = default;

// One row: the panel has no room for the whole reason, which the tooltip and the log give.
void VolumePane::checkbox() {
    ImGui::Separator();
    if (ImGui::Checkbox("3-D view", &shown_) && shown_) {
        trial_done_ = true;  // the user's choice stands over auto's
        reason_.clear();
        summary_.clear();
    }
    if (summary_.empty()) return;
    ImGui::SameLine();
    ImGui::TextDisabled("%s", summary_.c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", reason_.c_str());
}

// Auto's trial takes no room: the slicers move aside only for a pane that stays.
float VolumePane::width(ImVec2 screen) const {
    return shown_ && trial_done_ ? column_width(screen) : 0;
}

float VolumePane::column_width(ImVec2 screen) {
    return std::clamp(0.28f * screen.x, 240.0f, 0.45f * screen.x);
}

void VolumePane::turn_off(const std::string& reason, const std::string& summary) {
    shown_ = false;
    reason_ = reason;
    summary_ = summary;
    std::printf("%s\n", reason.c_str());
}

// GL is touched only once the pane shows: a hidden pane costs nothing.
bool VolumePane::ensure_renderer() {
    if (renderer_) return true;
    try {
        const GlFunctions gl = load_gl_functions(
            [](const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); });
        renderer_ = std::make_unique<PaneRenderer>(gl);
        return true;
    } catch (const std::exception& e) {
        turn_off(std::string("3-D view off: ") + e.what(), "off: no GL for it (hover)");
        return false;
    }
}

void VolumePane::draw(const Engine& engine, ImVec2 screen, float top) {
    if (!shown_ || !ensure_renderer()) return;
    const float w = column_width(screen);
    // Below the image: the buttons and three lines of text, in the UI's own text size.
    const float below = 4 * ImGui::GetFrameHeightWithSpacing() + ImGui::GetStyle().WindowPadding.y;
    const float side = std::max(
        16.0f, std::min(w - 2 * ImGui::GetStyle().WindowPadding.x, screen.y - top - below));
    try {
        follow_if_due(engine);
        if (!trial_done_) return trial_frame({side, side});
    } catch (const std::exception& e) {
        return fail(e);
    }
    ImGui::SetNextWindowPos({screen.x - w, top});
    ImGui::SetNextWindowSize({w, screen.y - top});
    ImGui::Begin("3-D view", nullptr,
                 ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                     ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
    try {
        image({side, side});
        controls();
    } catch (const std::exception& e) {
        fail(e);
    }
    ImGui::End();
}

// A scene the renderer cannot show: say so, and the trainer goes on without the pane.
void VolumePane::fail(const std::exception& e) {
    turn_off(std::string("3-D view off: ") + e.what(), "off: cannot show it (hover)");
}

// Auto's frames, drawn unseen at the pane's size once there are weights to show (before them a
// frame shows nothing and costs nothing, so it measures nothing).
void VolumePane::trial_frame(ImVec2 size) {
    if (!renderer_->weight_version()) return;
    const double ms = renderer_->render(int(size.x * scale_), int(size.y * scale_), false);
    adapt_scale();
    judge_frame(ms);
}

// Each new version costs the renderer an upload and a pass over the volume's bricks (where the
// network can show anything): taken at most ten times a second, as the picture is redrawn.
void VolumePane::follow_if_due(const Engine& engine) {
    if (!engine_changed_) return;
    if (renderer_->has_scene() && Clock::now() - last_follow_ < kWeightsInterval) return;
    renderer_->follow(engine);
    engine_changed_ = false;
    last_follow_ = Clock::now();
}

// The image as a button, so that drags on it stay its own: left orbits, right moves the cut.
void VolumePane::image(ImVec2 size) {
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImGui::InvisibleButton("view", size,
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight);
    const InputDelta input = pointer_input();
    renderer_->apply(input);
    draw_frame(moves_view(input), size);
    const auto texture = reinterpret_cast<ImTextureID>(std::uintptr_t(renderer_->texture()));
    // GL's rows are bottom-up: v runs from 1 at the top to 0.
    ImGui::GetWindowDrawList()->AddImage(texture, at, {at.x + size.x, at.y + size.y}, {0, 1},
                                         {1, 0});
}

InputDelta VolumePane::pointer_input() const {
    const ImGuiIO& io = ImGui::GetIO();
    InputDelta input;
    if (ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
        input.drag_x = io.MouseDelta.x;
        input.drag_y = io.MouseDelta.y;
    }
    if (ImGui::IsItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Right))
        input.cut_drag = -io.MouseDelta.y;  // upwards moves the plane forward
    if (!ImGui::IsItemHovered()) return input;
    input.scroll = io.MouseWheel;
    if (!io.WantTextInput)
        for (const ImWchar c : io.InputQueueCharacters)
            if (const auto key = view_key_for_char(c); key && pane_key(*key))
                input.keys.push_back(*key);
    return input;
}

// Buttons for what the renderer's window does with keys; they go through the same controls.
void VolumePane::controls() {
    InputDelta keys;
    bool cuts = renderer_->view().cuts_on && !renderer_->view().cuts.empty();
    if (ImGui::Checkbox("cut (c)", &cuts)) keys.keys.push_back(ViewKey::ToggleCuts);
    ImGui::SameLine();
    if (ImGui::Button("cut -")) keys.keys.push_back(ViewKey::FirstCutBack);
    ImGui::SameLine();
    if (ImGui::Button("cut +")) keys.keys.push_back(ViewKey::FirstCutForward);
    ImGui::SameLine();
    if (ImGui::Button("reset (r)")) keys.keys.push_back(ViewKey::ResetView);
    renderer_->apply(keys);
    controls_moved_ |= moves_view(keys);  // drawn whole next frame, as a drag would be
    ImGui::TextWrapped("left-drag orbit, wheel zoom, right-drag the cut");
    ImGui::TextDisabled("%.0f ms a frame at %s size", renderer_->expected_frame_ms(),
                        scale_ == 1 ? "full" : "half");
    ImGui::TextDisabled("step %.1f voxels%s", renderer_->step(),
                        renderer_->drawing_rows() ? ", drawing rows" : "");
}

// A whole frame while the view moves (coarser as it needs: the user orbits, nobody paints);
// otherwise, when the picture would change (new weights or size, a coarse frame to sharpen),
// rows within the budget each UI frame, so that painting keeps its frame rate however slow a
// whole frame is.
void VolumePane::draw_frame(bool moved, ImVec2 size) {
    const int w = std::max(1, int(size.x * scale_)), h = std::max(1, int(size.y * scale_));
    const bool resized = w != renderer_->width() || h != renderer_->height();
    if (std::exchange(controls_moved_, false) || moved) {
        renderer_->render(w, h, true);
        return;
    }
    // A new size starts rows too (black until they come): a whole frame would stall painting.
    if (!resized && !renderer_->drawing_rows() && !renderer_->stale() && !renderer_->coarse())
        return;
    // The fewest rows may cost more than the budget (a 4-row block on llvmpipe): then the next
    // UI frames draw none until the overrun is paid back, so the average keeps to the budget.
    if (rows_debt_ms_ > 0) {
        rows_debt_ms_ -= kRowsBudgetMs;
        return;
    }
    const auto start = Clock::now();
    renderer_->render_rows(w, h, kRowsBudgetMs);
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    rows_debt_ms_ = std::max(0.0, ms - kRowsBudgetMs);
    adapt_scale();  // as soon as the rows say so: the rest of the frame comes at the new size
}

// A GL this slow for a whole frame at rest draws the pane at half its size, scaled up: a
// quarter of the rays. Once: the size does not flip back and forth.
void VolumePane::adapt_scale() {
    if (scale_ == 1 && renderer_->weight_version() &&
        renderer_->expected_frame_ms() > kHalfSizeAboveMs)
        scale_ = 0.5f;
}

void VolumePane::judge_frame(double ms) {
    trial_ms_.push_back(ms);
    // A frame far over the budget decides at once: five of them would stall the window.
    const bool clearly_slow = trial_ms_.size() > 1 && ms > 4 * kFrameBudgetMs;
    if (!clearly_slow && trial_ms_.size() <= kTrialFrames) return;
    trial_done_ = true;
    trial_ms_.erase(trial_ms_.begin());  // the first frame pays the driver's shader compile
    const double typical = median(trial_ms_);
    char line[256];
    if (typical > kFrameBudgetMs) {
        std::snprintf(line, sizeof line,
                      "3-D view off: %.0f ms a frame with it on %s (> %.0f ms); tick to show it "
                      "anyway",
                      typical, renderer_->gl_renderer().c_str(), kFrameBudgetMs);
        char summary[64];
        std::snprintf(summary, sizeof summary, "off: %.0f ms a frame (> %.0f)", typical,
                      kFrameBudgetMs);
        turn_off(line, summary);
        return;
    }
    std::snprintf(line, sizeof line, "3-D view on: %.0f ms a frame on %s (<= %.0f ms)", typical,
                  renderer_->gl_renderer().c_str(), kFrameBudgetMs);
    std::printf("%s\n", line);
}

}  // namespace volpaint
