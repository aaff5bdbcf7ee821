#include "trainer/window/pane_renderer.h"

#include <algorithm>
#include <chrono>

#include "renderer/interactive_step.h"
#include "renderer/scene_builder.h"
#include "renderer/shader_generator.h"
#include "trainer/engine/engine.h"
#include "trainer/engine/engine_scene.h"

namespace volpaint {

namespace {

// Frozen materials' weights are final, but a restored session may bring other ones under the
// same scene: their versions tell.
std::vector<std::pair<std::uint32_t, std::uint64_t>> frozen_versions(const Engine& engine) {
    std::vector<std::pair<std::uint32_t, std::uint64_t>> out;
    for (const PaintedMaterial& m : engine.materials())
        if (m.frozen) out.emplace_back(m.id, m.weights ? m.weights->version : 0);
    return out;
}

}  // namespace

// The pane starts at 1 x 1: its size comes with the first frame.
PaneRenderer::PaneRenderer(GlFunctions gl) : target_(gl, 1, 1), renderer_(target_) {
    view_.camera = home_;
}

void PaneRenderer::follow(const Engine& engine) {
    protocol::Scene scene = engine_scene(engine);
    FrozenVersions frozen = frozen_versions(engine);
    const std::vector<WeightSet> weights = engine.weights();
    if (!renderer_.has_scene() || engine.voxels().shared_overview() != volume_ ||
        !(scene == scene_) || frozen != frozen_) {
        // A live network the shader cannot hold is baked instead, as the renderer does.
        const int limit =
            max_live_hidden(renderer_.fragment_uniform_vectors(), scene.spec.input_count());
        renderer_.set_scene(
            build_render_scene(scene, engine.voxels().shared_overview(), weights, limit));
        volume_ = engine.voxels().shared_overview();
        scene_ = std::move(scene);
        frozen_ = std::move(frozen);
        stale_ = true;
    }
    for (const WeightSet& w : weights) stale_ |= renderer_.update_weights(w);
}

void PaneRenderer::apply(const InputDelta& input) {
    apply_input(input, home_, view_);
}

RenderSettings PaneRenderer::settings() const {
    RenderSettings s;
    s.background = {0.06f, 0.06f, 0.07f};  // Dear ImGui's dark window background
    s.cuts = active_cuts(view_);
    return s;
}

double PaneRenderer::draw(const RenderSettings& settings) {
    const auto start = std::chrono::steady_clock::now();
    const GlFunctions& gl = target_.gl();
    GLint host = 0;
    gl.GetIntegerv(GL_FRAMEBUFFER_BINDING, &host);
    renderer_.render(view_.camera, settings);
    target_.present();  // waits: the time measured is the frame's, not its submission's
    gl.BindFramebuffer(GL_FRAMEBUFFER, GLuint(host));
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}

double PaneRenderer::render(int width, int height, bool moving) {
    target_.resize(width, height);
    step_ = interactive_step(kRestStep, step_, moving, last_ms_, kMovingBudgetMs);
    rows_done_.reset();
    stale_ = false;
    RenderSettings s = settings();
    s.step_voxels = step_;
    last_ms_ = frame_ms_ = draw(s);
    return last_ms_;
}

bool PaneRenderer::render_rows(int width, int height, double budget_ms) {
    if (!rows_done_ || width != target_.width() || height != target_.height()) {
        target_.resize(width, height);
        rows_done_ = 0;
        rows_ms_ = 0;
        last_rows_ = kFirstRows;
        step_ = kRestStep;
        stale_ = false;
    }
    // Rows cost what the rays behind them meet: the empty rows above the volume are cheap, so
    // the count at most doubles from one call to the next instead of jumping into the volume.
    const int rows = ms_per_row_ > 0
                         ? std::clamp(int(budget_ms / ms_per_row_), kRowQuantum, 2 * last_rows_)
                         : kFirstRows;
    last_rows_ = rows;
    const int top = height - *rows_done_;  // GL counts rows from the bottom
    // Bands start on a multiple of the quantum: a GPU shades pixels in blocks (llvmpipe 4 x 4),
    // and a band across a block pays for all of it.
    const int bottom = std::max(0, (top - rows) / kRowQuantum * kRowQuantum);
    RenderSettings s = settings();
    s.step_voxels = step_;
    s.rows = RowBand{bottom, top};
    const double ms = draw(s);
    ms_per_row_ = ms / double(std::max(1, top - bottom));
    rows_ms_ += ms;
    *rows_done_ += top - bottom;
    if (*rows_done_ < height) return false;
    frame_ms_ = rows_ms_;
    rows_done_.reset();
    return true;
}

std::string PaneRenderer::gl_renderer() const {
    const GLubyte* name = target_.gl().GetString(GL_RENDERER);
    return name ? reinterpret_cast<const char*>(name) : "this GL";
}

}  // namespace volpaint
