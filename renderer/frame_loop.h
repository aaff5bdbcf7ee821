#pragma once
// The per-frame loop shared by the window and off-screen runs: ask the weight source for news
// (never blocking), upload only what changed, draw, show or save, report timing.
#include <chrono>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "renderer/gl_context.h"
#include "renderer/orbit_camera.h"
#include "renderer/volume_renderer.h"
#include "renderer/weight_source.h"

namespace volpaint {

struct FrameLoopOptions {
    int frames = -1;         // -1: until the window closes
    std::string out_prefix;  // non-empty: write PREFIX_0000.png ...
    OrbitCamera camera;
    RenderSettings settings;
    double budget_ms = 66;         // while the camera moves, coarser steps keep frames under this
    double frame_interval_ms = 0;  // start frames at least this far apart (off-screen runs)
    bool overlay = false;          // the status line drawn over the image (and into the PNGs)
    bool help_hint = false;        // the status line ends "h: help" (windows, where keys work)
    // Degrees the camera turns about the volume each frame, as a drag would (0: none); such
    // frames count as a moving view (coarser steps and bricks), for benchmarks of moving frames.
    float turn_deg = 0;
    // When the volume of a scene set before the loop arrived: the first frame logs how long
    // after it ("first frame 2.1 s after the volume arrived"). A scene the source hands over
    // in the loop is timed from then.
    std::optional<std::chrono::steady_clock::time_point> volume_arrived;
};

struct FrameRecord {
    double ms = 0;  // draw + finish (excluding PNG writing)
    std::uint64_t weight_version = 0;
    bool uploaded = false;
};

// The panel shown in the middle until a first scene arrives, from the source's state(): one
// clause per line, so a long reason is not cut off at the window's edge.
std::vector<std::string> waiting_lines(const std::string& state);

// Runs the loop; logs one line per frame to `log` (off-screen) or the window title (windowed).
// The context's input drives the view (view_controls.h); Esc ends the loop.
std::vector<FrameRecord> run_frame_loop(GlContext& context, VolumeRenderer& renderer,
                                        WeightSource& source, FrameLoopOptions options,
                                        std::ostream& log);

}  // namespace volpaint
