#pragma once
// The 3-D pane's picture: the renderer library's ray caster drawing the engine's scene and
// newest weights into a framebuffer object of the GL context current now (the trainer's
// window), seen through the renderer's own orbit camera and cut planes (renderer/view_controls.h).
// No ImGui here: trainer/window/volume_pane.h shows the texture and feeds the mouse in.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "protocol/scene.h"
#include "renderer/framebuffer_context.h"
#include "renderer/view_controls.h"
#include "renderer/volume_renderer.h"

namespace volpaint {

class Engine;

class PaneRenderer {
  public:
    // `gl`: the current context's entry points. Throws std::runtime_error when the context cannot
    // hold the pane's framebuffer.
    explicit PaneRenderer(GlFunctions gl);

    // Takes the engine's scene (when its volume, spec, materials or frozen weights changed) and its
    // live weights (when newer). Throws std::invalid_argument or std::runtime_error naming why the
    // renderer cannot show them (a volume too large for 3-D textures, a shader that fails).
    void follow(const Engine& engine);
    // The view's controls as volpaint-renderer's window has them.
    void apply(const InputDelta& input);

    // Draws a whole width x height frame, with a coarser step while `moving` (renderer/
    // interactive_step.h); waits for it and returns its milliseconds. The host's framebuffer
    // binding is left as it was.
    double render(int width, int height, bool moving);
    // Draws the next rows, top down, of a frame too slow for one call (at the rest step): as many
    // as the last rows' cost says fit in `budget_ms`; a new frame starts when none is under way,
    // and an earlier render's picture stays in the rows not drawn yet. True when it is complete.
    bool render_rows(int width, int height, double budget_ms);
    bool drawing_rows() const { return rows_done_.has_value(); }
    // Whether the scene or the weights changed since the last frame began.
    bool stale() const { return stale_; }
    // Whether the last whole frame took a coarser step than at rest (rows at rest sharpen it).
    bool coarse() const { return step_ > kRestStep && !drawing_rows(); }
    float step() const { return step_; }
    // Milliseconds of the last complete frame, whether drawn at once or row by row.
    double frame_ms() const { return frame_ms_; }
    // What a whole frame costs as far as known: the frame under way, at its last rows' cost,
    // when that says more than the last complete one.
    double expected_frame_ms() const {
        return std::max(frame_ms_, drawing_rows() ? ms_per_row_ * target_.height() : 0.0);
    }
    bool has_scene() const { return renderer_.has_scene(); }
    std::optional<std::uint64_t> weight_version() const { return renderer_.weight_version(); }

    GLuint texture() const { return target_.colour_texture(); }
    int width() const { return target_.width(); }
    int height() const { return target_.height(); }
    std::vector<std::uint8_t> read_rgb() const { return renderer_.read_rgb(); }  // top-down
    const ViewState& view() const { return view_; }
    // What the frames are drawn with, but for the step (render's own).
    RenderSettings settings() const;
    // GL_RENDERER of the context, for the reason the pane went off.
    std::string gl_renderer() const;

  private:
    static constexpr float kRestStep = 1.0f;
    static constexpr int kFirstRows = 8;  // of a frame drawn row by row, before any were timed
    static constexpr int kRowQuantum = 4;
    static constexpr double kMovingBudgetMs = 15;  // of the trainer's 33 ms, while the view moves

    using FrozenVersions = std::vector<std::pair<std::uint32_t, std::uint64_t>>;
    FramebufferContext target_;
    VolumeRenderer renderer_;
    std::shared_ptr<const Volume> volume_;  // the scene's: the engine's volume, or its overview
    protocol::Scene scene_;
    FrozenVersions frozen_;
    // Nearer and more oblique than volpaint-renderer's default: the pane is small.
    OrbitCamera home_{.azimuth_deg = 60, .elevation_deg = 25, .distance = 1.9f};
    ViewState view_;
    float step_ = kRestStep;
    double last_ms_ = 0;            // of the last whole frame: what the interactive step adapts to
    double frame_ms_ = 0;           // of the last complete frame, rows included
    std::optional<int> rows_done_;  // of the frame drawn row by row, from the top
    double rows_ms_ = 0;            // its time so far
    double ms_per_row_ = 0;         // the last rows' cost
    int last_rows_ = kFirstRows;
    bool stale_ = true;

    // Draws `settings` into the target, then puts the host's framebuffer back; milliseconds.
    double draw(const RenderSettings& settings);
};

}  // namespace volpaint
