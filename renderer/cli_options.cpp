#include "renderer/cli_options.h"

#include <sstream>
#include <stdexcept>

#include "common/base/command_line.h"
#include "common/volume/volume_load_flags.h"
#include "protocol/endpoint.h"
#include "protocol/tls_options.h"
#include "protocol/token_source.h"

namespace volpaint {

namespace {

// Camera and step defaults live in their structs; the help names them without repeating them.
CommandLine renderer_command_line() {
    CommandLine cli("volpaint-renderer",
                    "Ray-casts a volume classified by networks evaluated in the fragment shader. "
                    "In the window, h or F1 lists the keys.");
    cli.flag("offscreen", "no window (OSMesa unless --context egl; also when DISPLAY is unset)");
    cli.option("context", "egl|osmesa|glfw|auto",
               "who makes the GL context (auto: glfw with a DISPLAY, else osmesa)", "auto");
    cli.option("frames", "N", "render N frames (window: until closed; off-screen: 1)");
    cli.option("out", "PREFIX", "off-screen: write PREFIX_0000.png ...");
    cli.option("volume", "PATH", "NIfTI / raw+JSON volume (default: head phantom)");
    cli.option("phantom", "SIZE", "head phantom size when no --volume", "128");
    declare_volume_load_flags(cli);
    cli.option("connect", "HOST:PORT", "render what a trainer serves (volpaint-trainer --serve)");
    protocol::declare_token_options(cli, "the trainer's access");
    protocol::declare_client_tls_options(cli);
    cli.option("wait", "S", "off-screen with --connect: seconds to wait for the scene", "10");
    cli.option("weights", "FILE", "volpaint-weights/1 JSON: last set live, others frozen");
    cli.option_with_values("band", 2, "LO HI", "a known band-pass network instead of weights");
    cli.option("hidden", "H", "hidden units of the --band network", "8");
    cli.option("save-weights", "FILE", "write the weights used (e.g. --band's) and go on");
    cli.flag("freeze-all", "bake every weight set (no live network)");
    cli.option("width", "W", "image width", "512");
    cli.option("height", "H", "image height", "512");
    cli.option("azimuth", "DEG", "orbit camera azimuth (0: from +x, 90: from +y; default 90)");
    cli.option("elevation", "DEG", "orbit camera elevation (default 20)");
    cli.option("distance", "D", "camera distance, box = 1 (default 2.5)");
    cli.option("cut", "NX,NY,NZ,D", "cut away dot(n, x) > D (twice: a wedge)", std::nullopt, true);
    cli.option("frame-interval", "MS", "off-screen: start frames at least MS apart", "0");
    cli.option("live-path", "shader|bake|auto",
               "the live network in the fragment shader, or re-baked on the CPU at each weight "
               "version; auto measures both on the first frames and keeps the faster",
               "auto");
    cli.option("texture-budget", "MIB",
               "texture memory scenes may take; beyond it baked materials use 8 bits and auto "
               "does not offer the shader path (default: 3/4 of what the GPU reports, else 768)");
    cli.option("step", "S", "ray step in voxels, in (0, 1] (default 1)");
    cli.flag("overlay", "status line (fps, weights, connection) in the PNGs too");
    cli.option("ramp", "T,W|linear",
               "every material's probability -> opacity: threshold T, width W (e.g. 0.5,0.2), or "
               "the paper's linear mapping (default: each material's own, from the trainer)");
    cli.flag("no-shading", "no lighting");
    cli.flag("no-jitter", "no per-pixel ray offset");
    cli.flag("print-shader", "print the generated fragment shader");
    return cli;
}

int integer_at_least(const CommandLine& cli, const std::string& name, int min) {
    const int v = cli.get_int(name);
    if (v < min)
        throw std::invalid_argument("--" + name + ": needs an integer >= " + std::to_string(min));
    return v;
}

float number(const std::string& option, const std::string& text) {
    try {
        std::size_t used = 0;
        const float f = std::stof(text, &used);
        if (used == text.size()) return f;
    } catch (const std::exception&) {
    }
    throw std::invalid_argument(option + ": not a number: '" + text + "'");
}

CutPlane parse_cut(const std::string& text) {
    std::istringstream in(text);
    CutPlane c;
    char sep = 0;
    if (!(in >> c.normal.x >> sep >> c.normal.y >> sep >> c.normal.z >> sep >> c.offset))
        throw std::invalid_argument("--cut: expected NX,NY,NZ,D, got '" + text + "'");
    return c;
}

ContextKind parse_context(const std::string& text) {
    if (text == "auto") return ContextKind::Auto;
    if (text == "egl") return ContextKind::Egl;
    if (text == "osmesa") return ContextKind::OsMesa;
    if (text == "glfw") return ContextKind::Glfw;
    throw std::invalid_argument("--context: expected egl, osmesa, glfw or auto, got '" + text +
                                "'");
}

// Sets `target` from --name when given; otherwise the struct's default stays.
void maybe(const CommandLine& cli, const std::string& name, float& target) {
    if (cli.has(name)) target = static_cast<float>(cli.get_double(name));
}

void check(const CliOptions& o) {
    if (o.settings.step_voxels <= 0 || o.settings.step_voxels > 1)
        throw std::invalid_argument("--step: must be in (0, 1] voxels");
    if (o.camera.distance <= 0) throw std::invalid_argument("--distance: must be positive");
    if (!o.connect.empty() && (!o.weights_path.empty() || o.band_network))
        throw std::invalid_argument("--connect excludes --weights and --band");
    if (!o.weights_path.empty() && o.band_network)
        throw std::invalid_argument("--band and --weights exclude each other");
    if (o.offscreen && o.context == ContextKind::Glfw)
        throw std::invalid_argument("--context glfw opens a window: it excludes --offscreen");
}

}  // namespace

CliOptions parse_cli(const std::vector<std::string>& args) {
    CommandLine cli = renderer_command_line();
    CliOptions o;
    if (!cli.parse(args)) {
        o.help = true;
        return o;
    }
    const auto text = [&](const char* name) { return cli.has(name) ? cli.get(name) : ""; };
    o.offscreen = cli.has("offscreen");
    o.context = parse_context(cli.get("context"));
    if (cli.has("frames")) o.frames = integer_at_least(cli, "frames", 1);
    o.out_prefix = text("out");
    o.volume_path = text("volume");
    read_volume_load_flags(cli, o.load);
    o.phantom_size = integer_at_least(cli, "phantom", 8);
    o.connect = text("connect");
    o.token = protocol::resolve_token(cli).value_or("");
    if (!o.connect.empty())
        o.tls = protocol::resolve_client_tls(cli, protocol::parse_host_port(o.connect));
    o.wait_s = cli.get_double("wait");
    o.weights_path = text("weights");
    o.freeze_all = cli.has("freeze-all");
    if (cli.has("band")) {
        const auto band = cli.get_all("band");
        o.band_network = true;
        o.band_lo = number("--band", band[0]);
        o.band_hi = number("--band", band[1]);
    }
    o.band_hidden = integer_at_least(cli, "hidden", 2);
    o.save_weights_path = text("save-weights");
    o.width = integer_at_least(cli, "width", 1);
    o.height = integer_at_least(cli, "height", 1);
    maybe(cli, "azimuth", o.camera.azimuth_deg);
    maybe(cli, "elevation", o.camera.elevation_deg);
    maybe(cli, "distance", o.camera.distance);
    maybe(cli, "step", o.settings.step_voxels);
    o.frame_interval_ms = cli.get_double("frame-interval");
    o.live_path = parse_live_path(cli.get("live-path"));
    if (cli.has("texture-budget")) {
        o.texture_budget_mib = cli.get_double("texture-budget");
        if (!(*o.texture_budget_mib > 0))
            throw std::invalid_argument("--texture-budget: must be a positive number of MiB");
    }
    const auto cuts = cli.get_all("cut");
    if (cuts.size() > 2) throw std::invalid_argument("--cut: at most two planes");
    for (const auto& c : cuts) o.settings.cuts.push_back(parse_cut(c));
    if (cli.has("ramp")) o.ramp = parse_opacity_ramp(cli.get("ramp"));
    o.shading = !cli.has("no-shading");
    o.settings.jitter = !cli.has("no-jitter");
    o.overlay = cli.has("overlay");
    o.print_shader = cli.has("print-shader");
    check(o);
    return o;
}

ContextKind resolve_context(ContextKind requested, bool offscreen, const char* display) {
    if (requested != ContextKind::Auto) return requested;
    return offscreen || !display || !*display ? ContextKind::OsMesa : ContextKind::Glfw;
}

}  // namespace volpaint
