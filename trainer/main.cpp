// volpaint-trainer: paint material / not material on slices; a network trains and is served.
#include <cstdio>
#include <exception>

#include "common/command_line.h"
#include "common/feature_spec_text.h"
#include "common/optimiser.h"
#include "trainer/engine.h"
#include "trainer/headless.h"

namespace {

void declare_flags(volpaint::CommandLine& cli) {
    cli.flag("headless", "no window: apply --strokes files, train, export, optionally serve");
    cli.option("volume", "PATH", "volume (.nii, .nii.gz, .hdr/.img, raw + .json sidecar)",
               "/usr/share/mricron/templates/ch2.nii.gz");
    cli.option("strokes", "FILE.json",
               "volpaint-strokes/1 file; files in order, a new material name starts a material",
               std::nullopt, true);
    cli.option("hidden", "N", "hidden units of each material's network", "8");
    cli.option("features", "SPEC",
               "paper | value | tf2d | rgb6 | rgb12 | list of value,gradient,n6,n12,position,rgb",
               "paper");
    cli.option("optimiser", "NAME", "adam or sgd (with momentum, the paper's)", "adam");
    cli.option("learning-rate", "R", "step size (0: the optimiser's default)", "0");
    cli.option("seed", "N", "seed of the network's initial weights and sample order", "1");
    cli.option("train-seconds", "S", "training time per material", "3");
    cli.option("ground-truth", "MASK",
               "mask (voxels > 0) of the first material: prints error against time");
    cli.option("error-csv", "OUT.csv", "write the error-against-time table");
    cli.option("export-probability", "OUT.nii.gz",
               "float32 probability (more materials: OUT-<name>.nii.gz)");
    cli.option("export-labels", "OUT.nii.gz", "uint8 label map: 0 none, k = material k");
    cli.option("export-slices", "DIR", "classified x, y, z slices as PNG with the colour bar");
}

volpaint::HeadlessOptions headless_options(const volpaint::CommandLine& cli) {
    using namespace volpaint;
    HeadlessOptions o;
    o.volume = cli.get("volume");
    o.strokes = cli.get_all("strokes");
    o.spec = parse_feature_spec(cli.get("features"));
    o.training.hidden = cli.get_int("hidden");
    o.training.optimiser = optimiser_from_string(cli.get("optimiser"));
    if (cli.get_double("learning-rate") > 0)
        o.training.learning_rate = static_cast<float>(cli.get_double("learning-rate"));
    else if (o.training.optimiser == OptimiserKind::SgdMomentum)
        o.training.learning_rate = 0.1f;
    o.training.seed = static_cast<std::uint64_t>(cli.get_int("seed"));
    o.train_seconds = cli.get_double("train-seconds");
    if (cli.has("ground-truth")) o.ground_truth = cli.get("ground-truth");
    if (cli.has("error-csv")) o.error_csv = cli.get("error-csv");
    if (cli.has("export-probability")) o.export_probability = cli.get("export-probability");
    if (cli.has("export-labels")) o.export_labels = cli.get("export-labels");
    if (cli.has("export-slices")) o.export_slices = cli.get("export-slices");
    return o;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace volpaint;
    CommandLine cli("volpaint-trainer",
                    "Paint material / not material on slices; a network trains and is served.");
    declare_flags(cli);
    try {
        if (!cli.parse(argc, argv)) return 0;
        if (!cli.has("headless")) {
            std::fprintf(stderr, "volpaint-trainer: the window is not built yet; use --headless\n");
            return 2;
        }
        run_headless(headless_options(cli), nullptr);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "volpaint-trainer: %s\n", e.what());
        return 1;
    }
    return 0;
}
