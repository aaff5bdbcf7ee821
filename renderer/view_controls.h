#pragma once
// The window's controls as pure functions from input to view: orbit, zoom, reset, cut planes
// on/off and moved, the help overlay, quit. The frame loop keeps one ViewState per run.
#include <string>
#include <vector>

#include "renderer/orbit_camera.h"
#include "renderer/view_input.h"
#include "renderer/volume_renderer.h"

namespace volpaint {

inline constexpr float kCutKeyStep = 0.02f;    // box units (longest side 1) per [ or ] press
inline constexpr float kCutDragStep = 0.004f;  // box units per pixel of right-drag

struct ViewState {
    OrbitCamera camera;
    std::vector<CutPlane> cuts{};  // kept while toggled off, so c brings the same planes back
    bool cuts_on = true;
    bool help = false;
    bool quit = false;
};

// Applies one frame's input; `home` is where r puts the camera back (the command line's view).
void apply_input(const InputDelta& input, const OrbitCamera& home, ViewState& view);

// Whether the input moves the camera or a plane (what makes the next frames coarser).
bool moves_view(const InputDelta& input);

// The planes the renderer should cut with this frame.
std::vector<CutPlane> active_cuts(const ViewState& view);

// The help overlay's text: every key and mouse action, one per line, a tab between the keys and
// what they do (TextOverlay::draw_panel aligns the columns).
std::vector<std::string> help_lines();

}  // namespace volpaint
