// volpaint-trainer: paint material / not material on slices; a network trains and is served.
#include <pthread.h>
#include <signal.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <sstream>
#include <string>

#include "common/base/command_line.h"
#include "common/features/feature_spec_text.h"
#include "common/learning/optimiser.h"
#include "common/session/session.h"
#include "common/volume/volume_hash.h"
#include "common/volume/volume_io.h"
#include "common/volume/volume_load_flags.h"
#include "common/volume/volume_summary.h"
#include "protocol/tls_options.h"
#include "protocol/token_source.h"
#include "trainer/batch/apply_classifier.h"
#include "trainer/batch/headless.h"
#include "trainer/batch/mask_strokes.h"
#include "trainer/batch/stroke_script.h"
#include "trainer/engine/engine.h"
#include "trainer/engine/weight_server.h"
#include "trainer/window/error_dialog.h"
#include "trainer/window/session_location.h"
#include "trainer/window/trainer_app.h"

namespace {

// A default as --help shows it: 0.3, not 0.300000.
std::string shortest(float value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", double(value));
    return text;
}

// The corrective loop's simulated user (headless; the paper's figures 6 to 8).
void declare_corrective_flags(volpaint::CommandLine& cli) {
    cli.option("simulate-rounds", "N",
               "headless, with --ground-truth: N rounds of a simulated user correcting the "
               "classification after the strokes' training (3 slices, one per axis; up to "
               "--round-disks disks each, clipped to their true class); prints Dice per round",
               "0");
    cli.option("simulate-user", "WHO",
               "errors: paints the largest wrong regions of the slices with most wrong voxels; "
               "suggestions: paints at the trainer's suggestions, asking the truth only the label",
               "errors");
    cli.option("round-seconds", "S", "training time after each simulated round (warm)", "1");
    cli.option("round-disks", "N", "simulated user: disks per slice and round", "4");
    cli.option("round-radius", "R", "simulated user: disk radius in voxels", "4");
    cli.flag("round-drags",
             "simulated user (errors): drags along each wrong region instead of one disk in it");
}

void declare_flags(volpaint::CommandLine& cli) {
    cli.flag("headless", "no window: apply --strokes files, train, export, optionally serve");
    cli.option("paint-from", "MASK[:LABEL]",
               "paint the first material from a mask or label map's region (LABEL: that value): "
               "disks on the 3 slices through its centre, inside as material, outside as not");
    cli.option("apply", "WEIGHTS.json",
               "batch: classify --volume with weights saved by --export-weights and write "
               "--export-probability / --export-labels / --export-mesh (no painting, no training)");
    cli.positional("FILE", "the volume to open, as --volume (how a file manager opens one)");
    cli.option("volume", "PATH",
               "volume: .nii[.gz], .hdr/.img (NIfTI-1/2, Analyze), .nrrd, .nhdr, .mha, .mhd, "
               ".tif[f], .dcm, a DICOM series or TIFF folder, raw + .json sidecar",
               "/usr/share/mricron/templates/ch2.nii.gz");
    volpaint::declare_volume_load_flags(cli);
    cli.option("max-memory-mb", "MB", "refuse volumes larger than this in memory (0: half the RAM)",
               "0");
    cli.flag("reject-nonfinite",
             "refuse volumes with NaN/Inf voxels (default: count, report, read as the minimum)");
    cli.option("strokes", "FILE.json",
               "volpaint-strokes/1 file; files in order, a new material name starts a material",
               std::nullopt, true);
    const volpaint::TrainingOptions defaults;
    cli.option("hidden", "N", "hidden units of each material's network",
               std::to_string(defaults.hidden));
    cli.option("features", "SPEC",
               "recommended (paper, position2, posenc3) | paper | value | tf2d | rgb6 | rgb12 | or "
               "a list of value, gradient, n6, n12, position, position2, posenc1..8, rgb, "
               "perhaps after paper or recommended",
               "recommended");
    cli.option("optimiser", "NAME", "adam or sgd (with momentum, the paper's)", "adam");
    cli.option("learning-rate", "R", "step size (0: the optimiser's default)", "0");
    cli.option("seed", "N", "seed of the network's initial weights and sample order", "1");
    cli.option("train-seconds", "S", "training time per material", "3");
    cli.option("input-noise", "SIGMA", "training noise on intensity inputs (normalised units)",
               shortest(defaults.input_noise));
    cli.option("position-noise", "SIGMA", "training noise on position inputs (normalised units)",
               shortest(defaults.position_noise));
    cli.option("position-jitter", "P",
               "training jitter of each painted voxel's position (fraction of each axis; every "
               "position input follows it)",
               shortest(defaults.position_jitter));
    cli.option("position-box-margin", "M",
               "position inputs clamped into the painted box widened by M (fraction of each axis) "
               "so nothing extrapolates past the paint; negative: off",
               shortest(defaults.position_box_margin));
    cli.option("ground-truth", "MASK",
               "mask (voxels > 0) of the first material: prints error against time");
    cli.option("error-csv", "OUT.csv", "write the error-against-time table");
    declare_corrective_flags(cli);
    cli.option("export-probability", "OUT.nii.gz",
               "float32 probability; .nii.gz is compressed on every core, .nii is not (fastest); "
               "more materials: OUT-<name>.nii.gz");
    cli.option("export-labels", "OUT.nii.gz", "uint8 label map: 0 none, k = material k");
    cli.option("export-slices", "DIR", "classified x, y, z slices as PNG with the colour bar");
    cli.option("export-mesh", "OUT.stl|OUT.obj",
               "each material's surface at its ramp's centre, smoothed, in world mm (VTK)");
    cli.option("export-weights", "OUT.json",
               "every material's weights, spec and style (volpaint-renderer --weights)");
    cli.flag("serve",
             "serve the newest weights to renderers (headless: until stopped or --serve-seconds)");
    cli.option("listen", "ADDR:PORT",
               "where to serve (another address than loopback exposes the trainer)",
               "127.0.0.1:47800");
    volpaint::protocol::declare_token_options(cli, "renderers must present this");
    volpaint::protocol::declare_server_tls_options(cli);
    cli.option("serve-seconds", "S",
               "headless --serve: stop after S seconds (0: until SIGINT/SIGTERM)", "0");
    cli.option("session", "PATH",
               "window: session file, loaded if it exists, autosaved (default: one per volume, "
               "by its hash, under $XDG_DATA_HOME/volpaint/sessions)");
    cli.option("autosave-seconds", "S", "window: autosave interval (0: off)", "5");
    cli.option("convention", "radiological|neurological",
               "window: coronal and axial slices with the patient's right on the screen's left "
               "(radiological) or right (neurological); from the volume's sform/qform",
               "radiological");
    cli.option("size", "WxH", "window: size", "1280x800");
    cli.option("ui-scale", "S",
               "window: scale of text and controls (0: the monitor's, e.g. 2 on a HiDPI screen)",
               "0");
    cli.option("recent-file", "FILE",
               "window: the recent-volumes list (default $XDG_DATA_HOME/volpaint/recent.json)");
    cli.option("3d-view", "on|off|auto",
               "window: the 3-D view of the live classification beside the slicers (auto: on "
               "while its frames take at most 33 ms)",
               "auto");
    cli.option("exit-after", "S", "window (tests): quit after S seconds", "0");
    cli.option("screenshot", "PNG", "window (tests): screenshot written when quitting");
    cli.option("job-screenshot", "PNG",
               "window (tests): screenshot of the first frame a third into a background job");
    cli.option("frame-log", "FILE",
               "window (tests): per frame, milliseconds of the frame, the slicers, the draw");
    cli.option("debug-frame-sleep-ms", "MS",
               "window (tests): sleep this long each frame, as a slow machine would", "0");
    cli.flag("print-layout", "window (tests): print where each slicer draws its slice");
}

void read_corrective_options(const volpaint::CommandLine& cli, volpaint::HeadlessOptions& o) {
    o.simulate_rounds = cli.get_int("simulate-rounds");
    o.round_seconds = cli.get_double("round-seconds");
    o.simulated_user.kind = volpaint::simulated_user_from_string(cli.get("simulate-user"));
    o.simulated_user.disks_per_slice = cli.get_int("round-disks");
    o.simulated_user.disk_radius = cli.get_double("round-radius");
    o.simulated_user.drags = cli.has("round-drags");
}

volpaint::HeadlessOptions headless_options(const volpaint::CommandLine& cli) {
    using namespace volpaint;
    HeadlessOptions o;
    // A file manager (the .desktop file's %f) passes the volume as the one plain argument.
    o.volume = cli.has("FILE") ? cli.get("FILE") : cli.get("volume");
    o.strokes = cli.get_all("strokes");
    if (cli.has("paint-from")) o.paint_from = cli.get("paint-from");
    o.load.max_bytes = static_cast<std::uint64_t>(cli.get_double("max-memory-mb") * 1024 * 1024);
    if (cli.has("reject-nonfinite")) o.load.nonfinite = NonFinitePolicy::Reject;
    volpaint::read_volume_load_flags(cli, o.load);
    o.spec = parse_feature_spec(cli.get("features"));
    o.training.hidden = cli.get_int("hidden");
    o.training.optimiser = optimiser_from_string(cli.get("optimiser"));
    if (cli.get_double("learning-rate") > 0)
        o.training.learning_rate = static_cast<float>(cli.get_double("learning-rate"));
    else if (o.training.optimiser == OptimiserKind::SgdMomentum)
        o.training.learning_rate = 0.1f;
    o.training.seed = static_cast<std::uint64_t>(cli.get_int("seed"));
    o.train_seconds = cli.get_double("train-seconds");
    o.training.input_noise = static_cast<float>(cli.get_double("input-noise"));
    o.training.position_noise = static_cast<float>(cli.get_double("position-noise"));
    o.training.position_jitter = static_cast<float>(cli.get_double("position-jitter"));
    o.training.position_box_margin = static_cast<float>(cli.get_double("position-box-margin"));
    if (cli.has("ground-truth")) o.ground_truth = cli.get("ground-truth");
    if (cli.has("error-csv")) o.error_csv = cli.get("error-csv");
    read_corrective_options(cli, o);
    if (cli.has("export-probability")) o.export_probability = cli.get("export-probability");
    if (cli.has("export-labels")) o.export_labels = cli.get("export-labels");
    if (cli.has("export-slices")) o.export_slices = cli.get("export-slices");
    if (cli.has("export-weights")) o.export_weights = cli.get("export-weights");
    if (cli.has("export-mesh")) o.export_mesh = cli.get("export-mesh");
    return o;
}

std::unique_ptr<volpaint::WeightServer> start_server(const volpaint::CommandLine& cli,
                                                     const volpaint::Engine& engine) {
    volpaint::protocol::ServerOptions options;
    options.listen = volpaint::protocol::parse_host_port(cli.get("listen"));
    options.token = volpaint::protocol::resolve_token(cli).value_or("");
    options.tls = volpaint::protocol::resolve_server_tls(cli, options.listen);
    return std::make_unique<volpaint::WeightServer>(engine, std::move(options));
}

// The window's server settings: read now, resolved when its toggle turns serving on.
volpaint::ServeSettings serve_settings(const volpaint::CommandLine& cli) {
    volpaint::ServeSettings s;
    s.listen = volpaint::protocol::parse_host_port(cli.get("listen"));
    if (cli.has("token")) s.token_flag = cli.get("token");
    if (cli.has("token-file")) s.token_file = cli.get("token-file");
    if (const char* env = std::getenv(volpaint::protocol::kTokenEnvironment))
        s.token_environment = env;
    s.tls_mode = cli.get("tls");
    if (cli.has("tls-dir")) s.tls_dir = cli.get("tls-dir");
    return s;
}

// Blocks SIGINT and SIGTERM in every thread (call before any thread starts) so that the main
// thread can wait for them with sigwait: no handler, no global flag.
sigset_t block_stop_signals() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    return set;
}

void serve_until_stopped(const sigset_t& signals, double seconds) {
    if (seconds > 0) {
        const timespec limit{static_cast<time_t>(seconds),
                             static_cast<long>((seconds - std::floor(seconds)) * 1e9)};
        sigtimedwait(&signals, nullptr, &limit);
    } else {
        int received = 0;
        sigwait(&signals, &received);
    }
}

volpaint::ApplyOptions apply_options(const volpaint::CommandLine& cli) {
    const volpaint::HeadlessOptions h = headless_options(cli);
    return {.weights = cli.get("apply"),
            .volume = h.volume,
            .load = h.load,
            .export_probability = h.export_probability,
            .export_labels = h.export_labels,
            .export_mesh = h.export_mesh};
}

bool display_available() {
    return std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY");
}

void run_window_mode(const volpaint::CommandLine& cli) {
    using namespace volpaint;
    const HeadlessOptions o = headless_options(cli);
    auto volume = std::make_shared<const Volume>(load_volume(o.volume, o.load));
    std::printf("%s\n", describe(*volume).c_str());
    WindowOptions w;
    w.volume_hash = format_volume_hash(volume_hash(*volume));
    w.session_path = cli.has("session") ? cli.get("session") : default_session_path(w.volume_hash);
    std::printf("session %s\n", w.session_path.c_str());
    w.autosave_seconds = cli.get_double("autosave-seconds");
    w.convention = parse_convention(cli.get("convention"));
    w.volume_path = o.volume;
    w.load = o.load;
    w.ui_scale = static_cast<float>(cli.get_double("ui-scale"));
    if (cli.has("recent-file")) w.recent_file = cli.get("recent-file");
    w.probes.exit_after_seconds = cli.get_double("exit-after");
    if (cli.has("screenshot")) w.probes.screenshot_path = cli.get("screenshot");
    if (cli.has("job-screenshot")) w.probes.job_screenshot_path = cli.get("job-screenshot");
    if (cli.has("frame-log")) w.probes.frame_log_path = cli.get("frame-log");
    w.probes.print_layout = cli.has("print-layout");
    w.probes.frame_sleep_ms = static_cast<int>(cli.get_double("debug-frame-sleep-ms"));
    w.volume_pane = parse_pane_mode(cli.get("3d-view"));
    if (std::sscanf(cli.get("size").c_str(), "%dx%d", &w.width, &w.height) != 2)
        throw std::invalid_argument("--size expects WxH, e.g. 1280x800");
    std::unique_ptr<Engine> engine;
    if (std::filesystem::exists(w.session_path)) {
        const Session session = load_session(w.session_path);
        if (!session.volume_hash.empty() && session.volume_hash != w.volume_hash)
            throw std::runtime_error(w.session_path + ": a session of another volume (hash " +
                                     session.volume_hash + ", this one " + w.volume_hash +
                                     "); name another --session, or leave it out for this "
                                     "volume's own");
        engine = Engine::restore(volume, session);
        w.view = session.view;
        std::printf("restored session %s\n", w.session_path.c_str());
    } else {
        engine = std::make_unique<Engine>(volume, o.spec, o.training);
    }
    for (const auto& path : o.strokes) {
        const StrokeScript script = read_stroke_script(path);
        check_strokes(script.file, volume->dims(), path);
        // A restored session may hold this file's strokes already (the same command run again).
        const std::size_t skipped = engine->paint_new(script.file.strokes);
        if (skipped > 0)
            std::printf("%s: %zu of %zu strokes already in the session, not painted again\n",
                        path.c_str(), skipped, script.file.strokes.size());
    }
    if (!o.paint_from.empty() && engine->live().strokes.empty())  // a restored session has paint
        engine->paint(strokes_from_mask_file(o.paint_from, volume->dims(), o.load), false);
    w.serve = serve_settings(cli);
    w.serve_at_start = cli.has("serve");
    TrainerApp app(std::move(engine), std::move(w));
    app.run();
}

}  // namespace

int main(int argc, char** argv) {
    using namespace volpaint;
    CommandLine cli("volpaint-trainer",
                    "Paint material / not material on slices; a network trains and is served.");
    declare_flags(cli);
    // Scripts read stdout and stderr from one file: line buffering keeps them in order.
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    bool window_mode = false;  // a failure now is shown in a dialog too (error_dialog.h)
    try {
        if (!cli.parse(argc, argv)) return 0;
        if (cli.has("apply")) {
            apply_classifier(apply_options(cli));
            return 0;
        }
        if (!cli.has("headless") && display_available()) {
            window_mode = true;
            run_window_mode(cli);
            return 0;
        }
        if (!cli.has("headless")) std::printf("no display: running headless\n");
        // Only a serving run waits for SIGINT/SIGTERM (sigwait, after training); blocked in any
        // other run they would be ignored until it ended, so Ctrl+C or a kill did nothing.
        const sigset_t stop = cli.has("serve") ? block_stop_signals() : sigset_t{};
        std::unique_ptr<WeightServer> server;
        WeightsListener listener;
        if (cli.has("serve"))
            listener = [&](const Engine& e) {
                if (!server) server = start_server(cli, e);
                server->publish(e);
            };
        auto engine = run_headless(headless_options(cli), listener);
        if (server) {  // started by the listener when the engine was made
            server->publish(*engine);
            std::printf("serving the final weights (version %llu)%s\n",
                        static_cast<unsigned long long>(engine->version()),
                        cli.get_double("serve-seconds") > 0 ? "" : " until SIGINT/SIGTERM");
            serve_until_stopped(stop, cli.get_double("serve-seconds"));
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "volpaint-trainer: %s\n", e.what());
        if (window_mode && error_needs_dialog())
            show_error_dialog("volpaint trainer could not start", e.what());
        return 1;
    }
    return 0;
}
