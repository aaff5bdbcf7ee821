#pragma once
// Where the live material's network runs. The paper evaluates it in the fragment shader because
// its GPU was the fast path; on a render PC without one (llvmpipe) the CPU classifier re-baking
// the material at each new weight version, then a baked render, is several times faster. Which
// is faster is measured on the first frames, not assumed (LivePath::Auto).
#include <memory>
#include <string>
#include <vector>

#include "renderer/render_scene.h"

namespace volpaint {

enum class LivePath { Shader, Bake, Auto };
std::string to_string(LivePath path);
// "shader", "bake" or "auto"; throws std::invalid_argument naming the text.
LivePath parse_live_path(const std::string& text);

// The scene with its live material turned into one baked from `weights` (null: nothing yet).
// The material keeps its id and style.
RenderScene with_live_baked(const RenderScene& scene, std::shared_ptr<const WeightSet> weights);

// Auto's measurement: a few frames on the shader path, then a few on the bake path with the bake
// of each new weight version timed, then the cheaper per frame while weights change every frame
// (the bake path's worst case: training). Frames count only while a live network is shown.
class LivePathTrial {
  public:
    LivePath current() const { return current_; }  // Shader or Bake: what the next frame uses
    bool decided() const { return decided_; }
    void frame(double ms);  // a finished frame on current()
    void bake(double ms);   // one bake on the bake path
    // Decided without measuring, for `reason` (e.g. one path does not fit in memory).
    void settle(LivePath path, std::string reason);
    // Each frame once decided: frames since the live material's last new weight version. The
    // measurement assumed weights changing every frame; weights that settled (training done)
    // cost the bake path one bake and then its baked frames alone, so a shader choice turns to
    // the bake path where those are cheaper, and back to the shader when weights stream again.
    void weights_still_for(int frames);
    std::string summary() const;  // "bake (measured: shader 703 ms per frame; bake ...)"

  private:
    static constexpr int kSkip = 1;            // the first frame on a path builds its program
    static constexpr int kFrames = 3;          // then the median of these
    static constexpr int kSettledFrames = 10;  // this many frames without a new version: settled
    void decide();

    LivePath current_ = LivePath::Shader;
    bool decided_ = false;
    int skipped_ = 0;
    std::vector<double> shader_ms_, baked_ms_, bake_ms_;
    std::string reason_;           // settled: why
    bool baking_settled_ = false;  // on the bake path while the weights stand still
};

}  // namespace volpaint
