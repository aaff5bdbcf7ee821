#include "renderer/cli_options.h"

#include <sstream>
#include <stdexcept>

namespace volpaint {

namespace {
class Args {
  public:
    explicit Args(const std::vector<std::string>& a) : a_(a) {}
    bool more() const { return i_ < a_.size(); }
    std::string next() { return a_[i_++]; }
    std::string value(const std::string& option) {
        if (!more()) throw std::invalid_argument(option + ": missing value");
        return next();
    }
    float number(const std::string& option) {
        const std::string v = value(option);
        try {
            std::size_t used = 0;
            const float f = std::stof(v, &used);
            if (used != v.size()) throw std::invalid_argument(v);
            return f;
        } catch (const std::exception&) {
            throw std::invalid_argument(option + ": not a number: '" + v + "'");
        }
    }
    int integer(const std::string& option, int min) {
        const float f = number(option);
        if (f != float(int(f)) || int(f) < min)
            throw std::invalid_argument(option + ": needs an integer >= " + std::to_string(min));
        return int(f);
    }

  private:
    const std::vector<std::string>& a_;
    std::size_t i_ = 0;
};

CutPlane parse_cut(const std::string& option, const std::string& text) {
    std::istringstream in(text);
    CutPlane c;
    char sep = 0;
    if (!(in >> c.normal.x >> sep >> c.normal.y >> sep >> c.normal.z >> sep >> c.offset))
        throw std::invalid_argument(option + ": expected NX,NY,NZ,D, got '" + text + "'");
    return c;
}
}  // namespace

CliOptions parse_cli(const std::vector<std::string>& args) {
    CliOptions o;
    Args a(args);
    while (a.more()) {
        const std::string opt = a.next();
        if (opt == "--offscreen")
            o.offscreen = true;
        else if (opt == "--frames")
            o.frames = a.integer(opt, 1);
        else if (opt == "--out")
            o.out_prefix = a.value(opt);
        else if (opt == "--volume")
            o.volume_path = a.value(opt);
        else if (opt == "--phantom")
            o.phantom_size = a.integer(opt, 8);
        else if (opt == "--connect")
            o.connect = a.value(opt);
        else if (opt == "--token")
            o.token = a.value(opt);
        else if (opt == "--wait")
            o.wait_s = a.number(opt);
        else if (opt == "--weights")
            o.weights_path = a.value(opt);
        else if (opt == "--freeze-all")
            o.freeze_all = true;
        else if (opt == "--band") {
            o.band_network = true;
            o.band_lo = a.number(opt);
            o.band_hi = a.number(opt);
        } else if (opt == "--save-weights")
            o.save_weights_path = a.value(opt);
        else if (opt == "--hidden")
            o.band_hidden = a.integer(opt, 2);
        else if (opt == "--width")
            o.width = a.integer(opt, 1);
        else if (opt == "--height")
            o.height = a.integer(opt, 1);
        else if (opt == "--azimuth")
            o.camera.azimuth_deg = a.number(opt);
        else if (opt == "--elevation")
            o.camera.elevation_deg = a.number(opt);
        else if (opt == "--distance")
            o.camera.distance = a.number(opt);
        else if (opt == "--step")
            o.settings.step_voxels = a.number(opt);
        else if (opt == "--frame-interval")
            o.frame_interval_ms = a.number(opt);
        else if (opt == "--cut") {
            if (o.settings.cuts.size() == 2)
                throw std::invalid_argument("--cut: at most two planes");
            o.settings.cuts.push_back(parse_cut(opt, a.value(opt)));
        } else if (opt == "--no-shading")
            o.shading = false;
        else if (opt == "--no-jitter")
            o.settings.jitter = false;
        else if (opt == "--overlay")
            o.overlay = true;
        else if (opt == "--print-shader")
            o.print_shader = true;
        else if (opt == "--help" || opt == "-h")
            o.help = true;
        else
            throw std::invalid_argument(opt + ": unknown option (see --help)");
    }
    if (o.settings.step_voxels <= 0 || o.settings.step_voxels > 1)
        throw std::invalid_argument("--step: must be in (0, 1] voxels");
    if (o.camera.distance <= 0) throw std::invalid_argument("--distance: must be positive");
    if (!o.connect.empty() && (!o.weights_path.empty() || o.band_network))
        throw std::invalid_argument("--connect excludes --weights and --band");
    if (!o.weights_path.empty() && o.band_network)
        throw std::invalid_argument("--band and --weights exclude each other");
    return o;
}

std::string cli_usage() {
    return "volpaint-renderer [options]\n"
           "  --offscreen              OSMesa, no window (also when DISPLAY is unset)\n"
           "  --frames N --out PREFIX  render N frames, write PREFIX_0000.png ...\n"
           "  --volume PATH            NIfTI / raw+JSON volume (default: head phantom)\n"
           "  --phantom SIZE           head phantom size when no --volume (default 128)\n"
           "  --connect HOST:PORT [--token T] [--wait S]  render what a trainer serves "
           "(off-screen:\n"
           "                           wait up to S seconds, default 10, for its scene)\n"
           "  --weights FILE           volpaint-weights/1 JSON: last set live, others frozen\n"
           "  --band LO HI [--hidden H] a known band-pass network instead of a weight file\n"
           "  --save-weights FILE      write the weights used (e.g. the --band network) and go on\n"
           "  --freeze-all             bake every weight set (no live network)\n"
           "  --width W --height H     image size (default 512 x 512)\n"
           "  --azimuth A --elevation E --distance D   orbit camera (degrees, box = 1)\n"
           "  --cut NX,NY,NZ,D         cut away dot(n, x) > D (twice: a wedge)\n"
           "  --frame-interval MS      off-screen: start frames at least MS apart (follow "
           "training)\n"
           "  --step S                 step in voxels, <= 1 (default 1)\n"
           "  --overlay                status line (fps, weight version, connection) in the PNGs\n"
           "                           (always shown in a window)\n"
           "  --no-shading --no-jitter --print-shader\n";
}

}  // namespace volpaint
