#include "renderer/cli_options.h"

#include <sstream>
#include <stdexcept>
#include <utility>

#include "common/base/cli.h"
#include "common/volume/volume_load_flags.h"
#include "protocol/endpoint.h"
#include "protocol/tls_options.h"
#include "protocol/token_source.h"

namespace volpaint {

namespace {

CutPlane parse_cut(const std::string& text) {
    std::istringstream in(text);
    CutPlane c;
    char sep = 0;
    if (!(in >> c.normal.x >> sep >> c.normal.y >> sep >> c.normal.z >> sep >> c.offset))
        throw std::invalid_argument("--cut: expected NX,NY,NZ,D, got '" + text + "'");
    return c;
}

ContextKind parse_context(const std::string& text) {
    if (text == "egl") return ContextKind::Egl;
    if (text == "osmesa") return ContextKind::OsMesa;
    if (text == "glfw") return ContextKind::Glfw;
    return ContextKind::Auto;  // the only other word --context accepts
}

// Groups of flags, each bound to its field of `o`, which must outlive the parse.
struct RendererFlags {
    CliOptions& o;
    protocol::TokenFlags token;
    protocol::TlsFlags tls;
    std::vector<std::string> cuts;
};

void declare_output_flags(cli::Program& cli, CliOptions& o) {
    cli.group("Window and output");
    cli::flag(cli, "offscreen", o.offscreen,
              "no window (OSMesa unless --context egl; also when DISPLAY is unset)");
    cli::word(
        cli, "context", {"egl", "osmesa", "glfw", "auto"}, "auto",
        [&o](const std::string& w) { o.context = parse_context(w); },
        "who makes the GL context (auto: glfw with a DISPLAY, else osmesa)");
    cli::value(cli, "frames", o.frames, "N",
               "render N frames (window: until closed; off-screen: 1)")
        ->check(cli::positive())
        ->default_str("");
    cli::value(cli, "out", o.out_prefix, "PREFIX", "off-screen: write PREFIX_0000.png ...");
    cli::value(cli, "width", o.width, "W", "image width")->check(cli::positive());
    cli::value(cli, "height", o.height, "H", "image height")->check(cli::positive());
    cli::flag(cli, "overlay", o.overlay, "status line (fps, weights, connection) in the PNGs too");
}

void declare_volume_flags(cli::Program& cli, CliOptions& o) {
    cli.group("Volume");
    cli::value(cli, "volume", o.volume_path, "PATH",
               "NIfTI / raw+JSON volume (default: head phantom)");
    cli::value(cli, "phantom", o.phantom_size, "SIZE", "head phantom size when no --volume")
        ->check(cli::at_least(8));
    declare_volume_load_flags(cli, o.load);
}

void declare_connection_flags(cli::Program& cli, RendererFlags& f) {
    cli.group("Connecting to a trainer");
    cli::value(cli, "connect", f.o.connect, "HOST:PORT",
               "render what a trainer serves (volpaint-trainer --serve)");
    protocol::declare_token_options(cli, f.token, "the trainer's access");
    protocol::declare_client_tls_options(cli, f.tls);
    cli::value(cli, "wait", f.o.wait_s, "S",
               "off-screen with --connect: seconds to wait for the scene")
        ->check(cli::at_least(0));
}

void declare_weight_flags(cli::Program& cli, CliOptions& o) {
    cli.group("Networks");
    cli::value(cli, "weights", o.weights_path, "FILE",
               "volpaint-weights/1 JSON: last set live, others frozen");
    const auto set_band = [&o](const std::pair<float, float>& band) {
        o.band_network = true;
        o.band_lo = band.first;
        o.band_hi = band.second;
    };
    cli.app()
        .add_option_function<std::pair<float, float>>(
            "--band", set_band, "a known band-pass network instead of weights")
        ->type_name("LO HI");
    cli::value(cli, "hidden", o.band_hidden, "H", "hidden units of the --band network")
        ->check(cli::at_least(2));
    cli::value(cli, "save-weights", o.save_weights_path, "FILE",
               "write the weights used (e.g. --band's) and go on");
    cli::flag(cli, "freeze-all", o.freeze_all, "bake every weight set (no live network)");
}

void declare_view_flags(cli::Program& cli, RendererFlags& f) {
    CliOptions& o = f.o;
    cli.group("Camera and rendering");
    cli::value(cli, "azimuth", o.camera.azimuth_deg, "DEG",
               "orbit camera azimuth (0: from +x, 90: from +y)");
    cli::value(cli, "elevation", o.camera.elevation_deg, "DEG", "orbit camera elevation");
    cli::value(cli, "distance", o.camera.distance, "D", "camera distance, box = 1")
        ->check(cli::positive());
    cli::repeatable(cli, "cut", f.cuts, "NX,NY,NZ,D", "cut away dot(n, x) > D (twice: a wedge)");
    cli::word(
        cli, "live-path", {"shader", "bake", "auto"}, "auto",
        [&o](const std::string& w) { o.live_path = parse_live_path(w); },
        "the live network in the fragment shader, or re-baked on the CPU at each weight "
        "version; auto measures both on the first frames and keeps the faster");
    cli::word(
        cli, "bricks", {"auto", "on", "off"}, "auto",
        [&o](const std::string& w) {
            o.bricks = w == "on" ? BrickMode::On : w == "off" ? BrickMode::Off : BrickMode::Auto;
        },
        "the volume in 64^3 bricks in an atlas (only the bricks that can show resident, "
        "coarser while the view moves); auto: only where whole textures exceed the texture "
        "budget or GL_MAX_3D_TEXTURE_SIZE");
    cli.app()
        .add_option_function<double>(
            "--texture-budget", [&o](double mib) { o.texture_budget_mib = mib; },
            "texture memory scenes may take; beyond it baked materials use 8 bits and auto "
            "does not offer the shader path (default: 3/4 of what the GPU reports, else 768)")
        ->type_name("MIB")
        ->check(cli::positive());
    cli::value(cli, "step", o.settings.step_voxels, "S", "ray step in voxels, in (0, 1]");
    cli::parsed(
        cli, "ramp", "T,W|linear",
        [&o](const std::string& text) { o.ramp = parse_opacity_ramp(text); },
        "every material's probability -> opacity: threshold T, width W (e.g. 0.5,0.2), or "
        "the paper's linear mapping (default: each material's own, from the trainer)");
    cli.app().add_flag_callback(
        "--no-shading", [&o] { o.shading = false; }, "no lighting");
    cli.app().add_flag_callback(
        "--no-jitter", [&o] { o.settings.jitter = false; }, "no per-pixel ray offset");
}

void declare_test_flags(cli::Program& cli, CliOptions& o) {
    cli.group("Testing and benchmarks");
    cli::value(cli, "frame-interval", o.frame_interval_ms, "MS",
               "off-screen: start frames at least MS apart")
        ->check(cli::at_least(0));
    cli::value(cli, "turn", o.turn_deg, "DEG",
               "turn the camera DEG about the volume each frame, as a drag does (the frames of "
               "a moving view: coarser steps and bricks)");
    cli::flag(cli, "print-shader", o.print_shader, "print the generated fragment shader");
}

void check(const CliOptions& o) {
    if (o.settings.step_voxels <= 0 || o.settings.step_voxels > 1)
        throw std::invalid_argument("--step: must be in (0, 1] voxels");
    if (!o.connect.empty() && (!o.weights_path.empty() || o.band_network))
        throw std::invalid_argument("--connect excludes --weights and --band");
    if (!o.weights_path.empty() && o.band_network)
        throw std::invalid_argument("--band and --weights exclude each other");
    if (o.offscreen && o.context == ContextKind::Glfw)
        throw std::invalid_argument("--context glfw opens a window: it excludes --offscreen");
}

}  // namespace

CliOptions parse_cli(const std::vector<std::string>& args) {
    CliOptions o;
    RendererFlags f{o, {}, {}, {}};
    cli::Program cli("volpaint-renderer",
                     "Ray-casts a volume classified by networks evaluated in the fragment shader. "
                     "In the window, h or F1 lists the keys.");
    declare_output_flags(cli, o);
    declare_volume_flags(cli, o);
    declare_connection_flags(cli, f);
    declare_weight_flags(cli, o);
    declare_view_flags(cli, f);
    declare_test_flags(cli, o);
    if (!cli.parse(args)) {
        o.help = true;
        return o;
    }
    o.token = protocol::resolve_token(f.token).value_or("");
    if (!o.connect.empty())
        o.tls = protocol::resolve_client_tls(f.tls, protocol::parse_host_port(o.connect));
    if (f.cuts.size() > 2) throw std::invalid_argument("--cut: at most two planes");
    for (const auto& c : f.cuts) o.settings.cuts.push_back(parse_cut(c));
    check(o);
    return o;
}

ContextKind resolve_context(ContextKind requested, bool offscreen, const char* display) {
    if (requested != ContextKind::Auto) return requested;
    return offscreen || !display || !*display ? ContextKind::OsMesa : ContextKind::Glfw;
}

}  // namespace volpaint
