#pragma once
// The 3-D pane's picture: the renderer library's ray caster drawing the engine's scene and
// newest weights into a framebuffer object of the GL context current now (the trainer's
// window), seen through the renderer's own orbit camera and cut planes (renderer/view_controls.h).
// No ImGui here: trainer/volume_pane.h shows the texture and feeds the mouse in.
#include <cstdint>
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

    // Takes the engine's scene (when its spec, materials or frozen weights changed) and its live
    // weights (when newer). Throws std::invalid_argument or std::runtime_error naming why the
    // renderer cannot show them (a volume too large for 3-D textures, a shader that fails).
    void follow(const Engine& engine);
    // The view's controls as volpaint-renderer's window has them.
    void apply(const InputDelta& input);

    // Draws a width x height frame, with a coarser step while `moving` (renderer/
    // interactive_step.h); waits for it and returns its milliseconds. The host's framebuffer
    // binding is left as it was.
    double render(int width, int height, bool moving);
    // Whether the scene or the weights changed since the last frame.
    bool stale() const { return stale_; }
    // Whether the last frame took a coarser step than at rest (one more frame makes it sharp).
    bool coarse() const { return step_ > kRestStep; }
    float step() const { return step_; }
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
    static constexpr double kMovingBudgetMs = 15;  // of the trainer's 33 ms, while the view moves

    using FrozenVersions = std::vector<std::pair<std::uint32_t, std::uint64_t>>;
    FramebufferContext target_;
    VolumeRenderer renderer_;
    protocol::Scene scene_;
    FrozenVersions frozen_;
    ViewState view_;
    OrbitCamera home_;
    float step_ = kRestStep;
    double last_ms_ = 0;
    bool stale_ = true;
};

}  // namespace volpaint
