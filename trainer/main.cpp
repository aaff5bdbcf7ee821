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

#include "common/base/cli.h"
#include "common/features/feature_spec_text.h"
#include "common/learning/training_flags.h"
#include "common/session/session.h"
#include "common/volume/memory_budget.h"
#include "common/volume/volume_hash.h"
#include "common/volume/volume_io.h"
#include "common/volume/volume_load_flags.h"
#include "common/volume/volume_summary.h"
#include "protocol/tls_options.h"
#include "protocol/token_source.h"
#include "trainer/batch/apply_classifier.h"
#include "trainer/batch/convert_to_bdv.h"
#include "trainer/batch/headless.h"
#include "trainer/batch/mask_strokes.h"
#include "trainer/batch/stroke_script.h"
#include "trainer/engine/engine.h"
#include "trainer/engine/volume_session.h"
#include "trainer/window/error_dialog.h"
#include "trainer/window/serve_control.h"
#include "trainer/window/trainer_app.h"

namespace {

using namespace volpaint;

// Everything the command line says, bound field by field; derived values are filled in by
// finish() after the parse.
struct TrainerFlags {
    HeadlessOptions o;
    WindowOptions w;
    std::string file;  // the positional FILE: --volume, as a file manager passes it
    std::string apply;
    std::string convert_to_bdv, output;
    bool headless = false, serve = false, reject_nonfinite = false, print_volume = false;
    double max_memory_mb = 0;
    double learning_rate = 0;  // 0: the optimiser's default
    std::string listen = "127.0.0.1:47800";
    protocol::TokenFlags token;
    protocol::TlsFlags tls;
    double serve_seconds = 0;
    std::string session;  // empty: the volume's own
    TrainerFlags() { o.volume = "/usr/share/mricron/templates/ch2.nii.gz"; }
};

void declare_volume_flags(cli::Program& cli, TrainerFlags& f) {
    cli.app()
        .add_option("FILE", f.file,
                    "the volume to open, as --volume (how a file manager opens one)")
        ->type_name("");
    cli.group("Volume");
    cli::value(cli, "volume", f.o.volume, "PATH",
               "volume: .nii[.gz], .hdr/.img (NIfTI-1/2, Analyze), .nrrd, .nhdr, .mha, .mhd, "
               ".tif[f], .dcm, a DICOM series or TIFF folder, raw + .json sidecar, .h5 (HDF5, "
               "ilastik), a BigDataViewer .xml");
    declare_volume_load_flags(cli, f.o.load);
    cli::value(cli, "max-memory-mb", f.max_memory_mb, "MB",
               "refuse volumes larger than this in memory (0: half the RAM)")
        ->check(cli::at_least(0));
    cli::flag(cli, "reject-nonfinite", f.reject_nonfinite,
              "refuse volumes with NaN/Inf voxels (default: count, report, read as the minimum)");
    cli::flag(cli, "print-volume", f.print_volume,
              "load the volume, print its summary and exit (1 with the reason when it is refused)");
}

void declare_painting_flags(cli::Program& cli, TrainerFlags& f) {
    cli.group("Painting and training");
    cli::flag(cli, "headless", f.headless,
              "no window: apply --strokes files, train, export, optionally serve");
    cli::repeatable(cli, "strokes", f.o.strokes, "FILE.json",
                    "volpaint-strokes/1 file; files in order, a new material name starts a "
                    "material");
    cli::value(cli, "paint-from", f.o.paint_from, "MASK[:LABEL]",
               "paint the first material from a mask or label map's region (LABEL: that value): "
               "disks on the 3 slices through its centre, inside as material, outside as not");
    cli::parsed(
        cli, "features", "SPEC",
        [&f](const std::string& text) { f.o.spec = parse_feature_spec(text); },
        "recommended (paper, position2, posenc3) | paper | value | tf2d | rgb6 | rgb12 | or "
        "a list of value, gradient, n6, n12, position, position2, posenc1..8, rgb, "
        "perhaps after paper or recommended")
        ->default_str("recommended");
    declare_training_flags(cli, f.o.training, f.learning_rate);
    cli::value(cli, "train-seconds", f.o.train_seconds, "S", "training time per material")
        ->check(cli::at_least(0));
    cli::value(cli, "ground-truth", f.o.ground_truth, "MASK",
               "mask (voxels > 0) of the first material: prints error against time");
    cli::value(cli, "error-csv", f.o.error_csv, "OUT.csv", "write the error-against-time table");
}

// The corrective loop's simulated user (headless; the paper's figures 6 to 8).
void declare_corrective_flags(cli::Program& cli, HeadlessOptions& o) {
    SimulatedUserOptions& user = o.simulated_user;
    cli.group("Corrective loop");
    cli::value(cli, "simulate-rounds", o.simulate_rounds, "N",
               "headless, with --ground-truth: N rounds of a simulated user correcting the "
               "classification after the strokes' training (3 slices, one per axis; up to "
               "--round-disks disks each, clipped to their true class); prints Dice per round")
        ->check(cli::at_least(0));
    cli::word(
        cli, "simulate-user", {"errors", "suggestions"}, "errors",
        [&user](const std::string& who) { user.kind = simulated_user_from_string(who); },
        "errors: paints the largest wrong regions of the slices with most wrong voxels; "
        "suggestions: paints at the trainer's suggestions, asking the truth only the label");
    cli::value(cli, "round-seconds", o.round_seconds, "S",
               "training time after each simulated round (warm)")
        ->check(cli::at_least(0));
    cli::value(cli, "round-disks", user.disks_per_slice, "N",
               "simulated user: disks per slice and round")
        ->check(cli::positive());
    cli::value(cli, "round-radius", user.disk_radius, "R", "simulated user: disk radius in voxels")
        ->check(cli::at_least(0));
    cli::flag(cli, "round-drags", user.drags,
              "simulated user (errors): drags along each wrong region instead of one disk in it");
}

void declare_export_flags(cli::Program& cli, TrainerFlags& f) {
    cli.group("Exports");
    cli::value(cli, "apply", f.apply, "WEIGHTS.json",
               "batch: classify --volume with weights saved by --export-weights and write "
               "--export-probability / --export-labels / --export-mesh (no painting, no training)");
    cli::value(cli, "export-probability", f.o.export_probability, "OUT.nii.gz",
               "float32 probability; .nii.gz is compressed on every core, .nii is not (fastest); "
               "more materials: OUT-<name>.nii.gz");
    cli::value(cli, "export-labels", f.o.export_labels, "OUT.nii.gz",
               "uint8 label map: 0 none, k = material k");
    cli::value(cli, "export-slices", f.o.export_slices, "DIR",
               "classified x, y, z slices as PNG with the colour bar");
    cli::value(cli, "export-mesh", f.o.export_mesh, "OUT.stl|OUT.obj",
               "each material's surface at its ramp's centre, smoothed, in world mm (VTK)");
    cli::value(cli, "export-weights", f.o.export_weights, "OUT.json",
               "every material's weights, spec and style (volpaint-renderer --weights)");
    CLI::Option* convert =
        cli::value(cli, "convert-to-bdv", f.convert_to_bdv, "IN",
                   "write IN as a BigDataViewer XML + HDF5 pyramid (Fiji opens it), with progress; "
                   "a run cut off continues where it stopped");
    // Given alone it would be ignored: the user would look for a file never written.
    cli::value(cli, "output", f.output, "OUT.xml",
               "--convert-to-bdv: the XML to write, its .h5 beside it (default: beside IN)")
        ->needs(convert);
}

void declare_serving_flags(cli::Program& cli, TrainerFlags& f) {
    cli.group("Serving");
    cli::flag(cli, "serve", f.serve,
              "serve the newest weights to renderers (headless: until stopped or --serve-seconds)");
    cli::value(cli, "listen", f.listen, "ADDR:PORT",
               "where to serve (another address than loopback exposes the trainer)");
    protocol::declare_token_options(cli, f.token, "renderers must present this");
    protocol::declare_server_tls_options(cli, f.tls);
    cli::value(cli, "serve-seconds", f.serve_seconds, "S",
               "headless --serve: stop after S seconds (0: until SIGINT/SIGTERM)")
        ->check(cli::at_least(0));
}

void declare_window_flags(cli::Program& cli, TrainerFlags& f) {
    WindowOptions& w = f.w;
    cli.group("Window");
    cli::value(cli, "session", f.session, "PATH",
               "session file, loaded if it exists, autosaved (default: one per volume, by its "
               "hash, under $XDG_DATA_HOME/volpaint/sessions)");
    cli::value(cli, "autosave-seconds", w.autosave_seconds, "S", "autosave interval (0: off)")
        ->check(cli::at_least(0));
    cli::word(
        cli, "convention", {"radiological", "neurological"}, "radiological",
        [&w](const std::string& word) { w.convention = parse_convention(word); },
        "coronal and axial slices with the patient's right on the screen's left "
        "(radiological) or right (neurological); from the volume's sform/qform");
    cli::parsed(
        cli, "size", "WxH",
        [&w](const std::string& text) {
            if (std::sscanf(text.c_str(), "%dx%d", &w.width, &w.height) != 2 || w.width <= 0 ||
                w.height <= 0)
                throw std::invalid_argument("--size expects WxH, e.g. 1280x800, got '" + text +
                                            "'");
        },
        "the window's size in pixels")
        ->default_str("1280x800");
    cli::value(cli, "ui-scale", w.ui_scale, "S",
               "scale of text and controls (0: the monitor's, e.g. 2 on a HiDPI screen)")
        ->check(cli::at_least(0));
    cli::value(cli, "recent-file", w.recent_file, "FILE",
               "the recent-volumes list (default $XDG_DATA_HOME/volpaint/recent.json)");
    cli::word(
        cli, "3d-view", {"on", "off", "auto"}, "auto",
        [&w](const std::string& word) { w.volume_pane = parse_pane_mode(word); },
        "the 3-D view of the live classification beside the slicers (auto: on while its "
        "frames take at most 33 ms)");
}

// The window's test probes: what the window tests and benchmarks drive it with.
void declare_test_flags(cli::Program& cli, ProbeOptions& p) {
    cli.group("Testing and benchmarks");
    cli::value(cli, "exit-after", p.exit_after_seconds, "S", "window: quit after S seconds")
        ->check(cli::at_least(0));
    cli::value(cli, "screenshot", p.screenshot_path, "PNG",
               "window: screenshot written when quitting");
    cli::value(cli, "job-screenshot", p.job_screenshot_path, "PNG",
               "window: screenshot of the first frame a third into a background job");
    cli::value(cli, "frame-log", p.frame_log_path, "FILE",
               "window: per frame, milliseconds of the frame, the slicers, the draw");
    cli::value(cli, "debug-frame-sleep-ms", p.frame_sleep_ms, "MS",
               "window: sleep this long each frame, as a slow machine would")
        ->check(cli::at_least(0));
    cli::flag(cli, "print-layout", p.print_layout,
              "window: print where each slicer draws its slice");
}

void declare_flags(cli::Program& cli, TrainerFlags& f) {
    declare_volume_flags(cli, f);
    declare_painting_flags(cli, f);
    declare_corrective_flags(cli, f.o);
    declare_export_flags(cli, f);
    declare_serving_flags(cli, f);
    declare_window_flags(cli, f);
    declare_test_flags(cli, f.w.probes);
}

// What the flags imply beyond their own fields.
void finish(TrainerFlags& f) {
    HeadlessOptions& o = f.o;
    if (!f.file.empty()) o.volume = f.file;
    o.load.max_bytes = static_cast<std::uint64_t>(f.max_memory_mb * 1024 * 1024);
    if (f.reject_nonfinite) o.load.nonfinite = NonFinitePolicy::Reject;
    apply_learning_rate(f.learning_rate, o.training);
}

// The serve settings, window and headless alike: the flags as given, resolved when serving starts.
ServeSettings serve_settings(const TrainerFlags& f) {
    return {.listen = protocol::parse_host_port(f.listen), .token = f.token, .tls = f.tls};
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

ApplyOptions apply_options(const TrainerFlags& f) {
    const HeadlessOptions& h = f.o;
    return {.weights = f.apply,
            .volume = h.volume,
            .load = h.load,
            .export_probability = h.export_probability,
            .export_labels = h.export_labels,
            .export_mesh = h.export_mesh};
}

bool display_available() {
    return std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY");
}

void paint_from_command_line(const HeadlessOptions& o, Engine& engine) {
    const Dims dims = engine.dims();
    for (const auto& path : o.strokes) {
        const StrokeScript script = read_stroke_script(path);
        check_strokes(script.file, dims, path);
        // A restored session may hold this file's strokes already (the same command run again).
        std::size_t skipped = 0;
        try {
            skipped = engine.paint_new(script.file.strokes);
        } catch (const std::invalid_argument& e) {  // past a limit (kMaxStrokes): name the file
            throw StrokeError(path + ": " + e.what());
        }
        if (skipped > 0)
            std::printf("%s: %zu of %zu strokes already in the session, not painted again\n",
                        path.c_str(), skipped, script.file.strokes.size());
    }
    if (!o.paint_from.empty() && engine.live().strokes().empty())  // a restored session has paint
        engine.paint(strokes_from_mask_file(o.paint_from, dims, o.load), false);
}

void run_window_mode(TrainerFlags& f) {
    const HeadlessOptions& o = f.o;
    std::printf("%s\n", memory_budget_line(o.load).c_str());
    // Before the window opens, a long step (coarser levels built once) is told on the terminal.
    std::string last_step;
    int last_tenth = -1;
    const auto told = [&](const std::string& step, double fraction) {
        const int tenth = static_cast<int>(fraction * 10);
        if (!step.starts_with("building") || (step == last_step && tenth == last_tenth)) return;
        if (step != last_step)
            std::printf("%s\n", step.c_str());
        else
            std::printf("  %d %%\n", tenth * 10);
        std::fflush(stdout);
        last_step = step;
        last_tenth = tenth;
    };
    OpenedVolume opened = open_volume_session({.volume_path = o.volume,
                                               .session_path = f.session,
                                               .load = o.load,
                                               .spec_for = [&o](const Volume&) { return o.spec; },
                                               .training = o.training},
                                              told);
    std::printf("%s\n", describe(opened.engine->voxels()).c_str());
    std::printf("session %s\n", opened.session_path.c_str());
    if (opened.restored) std::printf("restored session %s\n", opened.session_path.c_str());
    WindowOptions w = f.w;
    w.volume_hash = opened.hash;
    w.session_path = opened.session_path;
    w.volume_path = o.volume;
    w.load = o.load;
    w.view = opened.view;
    std::unique_ptr<Engine> engine = std::move(opened.engine);
    paint_from_command_line(o, *engine);
    w.serve = serve_settings(f);
    w.serve_at_start = f.serve;
    TrainerApp app(std::move(engine), std::move(w));
    app.run();
}

void run_headless_mode(const TrainerFlags& f) {
    if (!f.headless) std::printf("no display: running headless\n");
    std::printf("%s\n", memory_budget_line(f.o.load).c_str());
    // Only a serving run waits for SIGINT/SIGTERM (sigwait, after training); blocked in any
    // other run they would be ignored until it ended, so Ctrl+C or a kill did nothing.
    const sigset_t stop = f.serve ? block_stop_signals() : sigset_t{};
    ServeControl server(serve_settings(f));
    WeightsListener listener;
    if (f.serve)
        listener = [&](const Engine& e) {
            if (!server.serving()) server.start(e);
            server.publish(e);
        };
    auto engine = run_headless(f.o, listener);
    if (server.serving()) {  // started by the listener when the engine was made
        server.publish(*engine);
        std::printf("serving the final weights (version %llu)%s\n",
                    static_cast<unsigned long long>(engine->version()),
                    f.serve_seconds > 0 ? "" : " until SIGINT/SIGTERM");
        serve_until_stopped(stop, f.serve_seconds);
    }
}

}  // namespace

int main(int argc, char** argv) {
    cli::Program cli("volpaint-trainer",
                     "Paint material / not material on slices; a network trains and is served.");
    TrainerFlags flags;
    declare_flags(cli, flags);
    // Scripts read stdout and stderr from one file: line buffering keeps them in order.
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    bool window_mode = false;  // a failure now is shown in a dialog too (error_dialog.h)
    try {
        if (!cli.parse(argc, argv)) return 0;
        finish(flags);
        if (flags.print_volume)
            std::printf("%s\n", describe(load_volume(flags.o.volume, flags.o.load)).c_str());
        else if (!flags.apply.empty())
            apply_classifier(apply_options(flags));
        else if (!flags.convert_to_bdv.empty())
            convert_to_bdv(flags.convert_to_bdv, flags.output, flags.o.load);
        else if (!flags.headless && display_available()) {
            window_mode = true;
            run_window_mode(flags);
        } else
            run_headless_mode(flags);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "volpaint-trainer: %s\n", e.what());
        if (window_mode && error_needs_dialog())
            show_error_dialog("volpaint trainer could not start", e.what());
        return 1;
    }
    return 0;
}
