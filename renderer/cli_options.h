#pragma once
// volpaint-renderer's command line.
#include <optional>
#include <string>
#include <vector>

#include "common/volume/volume_io.h"
#include "protocol/trainer_trust.h"
#include "renderer/orbit_camera.h"
#include "renderer/volume_renderer.h"

namespace volpaint {

// Which GlContext draws. Auto: a GLFW window when DISPLAY is set and --offscreen is not given,
// else OSMesa (EGL renders the same images at the same speed on llvmpipe; see README).
enum class ContextKind { Auto, Egl, OsMesa, Glfw };

struct CliOptions {
    bool offscreen = false;
    ContextKind context = ContextKind::Auto;
    int frames = -1;  // -1: until the window closes (off-screen: 1)
    std::string out_prefix;
    std::string volume_path;  // empty: the head phantom
    LoadOptions load;         // --dicom-series, --spacing, --keep-file-axes
    int phantom_size = 128;
    std::string weights_path;  // empty: a plain 1-D transfer function
    std::string connect;       // HOST:PORT of a trainer (volpaint-trainer --serve)
    std::string token;
    protocol::ClientTls tls;  // from --tls and its pins, for --connect's address
    double wait_s = 10;       // off-screen with --connect: how long to wait for the scene
    bool freeze_all = false;
    bool band_network = false;  // --band LO HI: a known network instead of a weight file
    float band_lo = 0, band_hi = 0;
    int band_hidden = 8;
    std::string save_weights_path;  // write the weights rendered from (e.g. a --band network)
    int width = 512, height = 512;
    OrbitCamera camera;
    RenderSettings settings;
    bool shading = true;
    bool print_shader = false;
    bool overlay = false;             // off-screen: draw the status line into the PNGs too
    std::optional<OpacityRamp> ramp;  // --ramp: every material's probability -> opacity
    LivePath live_path = LivePath::Auto;
    std::optional<double> texture_budget_mib;  // --texture-budget
    BrickMode bricks = BrickMode::Auto;        // --bricks
    double frame_interval_ms = 0;              // off-screen: start frames at least this far apart
    float turn_deg = 0;                        // --turn: degrees per frame, a moving view
    bool help = false;                         // --help was given and printed
};

// Parses the arguments after the program name (common/base/cli.h). With --help the help
// is printed and `help` is set. Throws std::invalid_argument naming the option and the reason.
CliOptions parse_cli(const std::vector<std::string>& args);

// The context Auto stands for, given --offscreen and the DISPLAY variable (null when unset).
ContextKind resolve_context(ContextKind requested, bool offscreen, const char* display);

}  // namespace volpaint
