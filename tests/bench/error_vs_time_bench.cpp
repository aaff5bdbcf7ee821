// Error against training time: trains on scripted strokes and, every --interval seconds of
// training (evaluation excluded from the clock), records the loss, the misclassification of the
// painted samples and, against a ground-truth mask, Dice and balanced error over the whole volume.
// Compares feature specs in one run. Prints tables, writes CSV. A plain main, not Google Benchmark.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/base/cli.h"
#include "common/base/random.h"
#include "common/classify/classify.h"
#include "common/features/normalisation.h"
#include "common/learning/network_trainer.h"
#include "common/learning/training_flags.h"
#include "common/paint/background_prior.h"
#include "common/paint/paint_layer.h"
#include "common/paint/strokes.h"
#include "common/volume/phantom.h"
#include "common/volume/segmentation_score.h"
#include "common/volume/volume_io.h"
#include "tests/bench/bench_main.h"

namespace volpaint {
namespace {

struct NamedSpec {
    std::string name;
    FeatureSpec spec;
};

FeatureSpec spec_by_name(const std::string& name) {
    FeatureSpec s{
        .channels = 1, .value = true, .gradient = false, .neighbours = 0, .position = false};
    if (name == "value") return s;
    if (name == "value_grad") return s.gradient = true, s;
    if (name == "paper11") return FeatureSpec::paper_scalar();
    if (name == "nbr6") return s.neighbours = 6, s;
    if (name == "paper11_sq") return FeatureSpec::paper_squared_scalar();
    if (name == "value_grad_sq")
        return s.gradient = true, s.position = true, s.position_squared = true, s;
    if (name == "nbr6_sq") return s.neighbours = 6, s.position = true, s.position_squared = true, s;
    if (name == "nbr6_pos") return s.neighbours = 6, s.position = true, s;
    if (name == "nbr12_pos") return s.neighbours = 12, s.position = true, s.gradient = true, s;
    throw std::invalid_argument("unknown spec '" + name + "'");
}

struct Sample {
    double seconds, loss, sample_error, dice, balanced_error, weight_norm;
};

struct Run {
    std::string spec, strokes;
    std::vector<Sample> curve;
    std::int64_t steps = 0;
    std::size_t samples = 0;
    double best_dice() const {
        double b = 0;
        for (const auto& s : curve) b = std::max(b, s.dice);
        return b;
    }
    // The first time Dice comes within 0.005 of its best: when training has, in effect, arrived.
    double seconds_to_best() const {
        const double b = best_dice();
        for (const auto& s : curve)
            if (s.dice >= b - 0.005) return s.seconds;
        return 0;
    }
    double final_dice() const { return curve.empty() ? 0 : curve.back().dice; }
    double dice_at(double t) const {
        double d = 0;
        for (const auto& s : curve)
            if (s.seconds <= t + 0.02) d = s.dice;
        return d;
    }
};

struct Options {
    TrainingOptions training;
    bool normalise_from_samples = false;  // else from the volume, as the trainer does
    double seconds = 10, interval = 0.1;
    int eval_threads = 0;
};

Run train_and_measure(const Volume& volume, const LabelVolume& truth, const NamedSpec& spec,
                      const PaintLayer& paint, const std::string& strokes_name, const Options& o) {
    using Clock = std::chrono::steady_clock;
    // As the engine trains: the paint's samples, then the background prior's.
    const SampleSet samples = BackgroundPrior(volume, spec.spec, o.training.background_prior_margin,
                                              o.training.background_prior_share)
                                  .with_prior(extract_samples(volume, spec.spec, paint));
    NetworkTrainer trainer(spec.spec,
                           o.normalise_from_samples
                               ? normalisation_from_samples(samples.features, samples.inputs)
                               : normalisation_from_volume(volume, spec.spec),
                           o.training);
    trainer.set_samples(samples);
    if (!trainer.ready())
        throw std::runtime_error(strokes_name + ": " + trainer.cannot_train_reason());
    Run run{spec.name, strokes_name, {}};
    std::vector<float> probabilities(volume.dims().count());
    Clock::duration trained{};
    const int intervals = static_cast<int>(std::lround(o.seconds / o.interval));
    for (int k = 1; k <= intervals; ++k) {
        const auto target = std::chrono::duration<double>(k * o.interval);
        const auto start = Clock::now();
        while (trained + (Clock::now() - start) < target) trainer.step();
        trained += Clock::now() - start;
        // Evaluation: off the training clock.
        const SampleScore on_samples = trainer.score();
        classify_volume(volume, spec.spec, trainer.export_weights(), probabilities,
                        {o.eval_threads});
        const SegmentationScore seg = score_segmentation(probabilities, truth);
        double norm = 0;
        const Network evaluated = trainer.evaluated();
        for (float p : evaluated.parameters()) norm += double(p) * p;
        run.curve.push_back({std::chrono::duration<double>(trained).count(), on_samples.loss,
                             on_samples.error, seg.dice, seg.balanced_error, std::sqrt(norm)});
    }
    run.steps = trainer.steps();
    run.samples = samples.size();
    return run;
}

void print_curve(const Run& r) {
    std::printf("  %-10s %-28s", r.spec.c_str(), r.strokes.c_str());
    for (double t : {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0})
        if (t <= r.curve.back().seconds + 1e-6) std::printf(" %6.3f", r.dice_at(t));
    std::printf(
        "  best %.3f @%.1fs  loss %.3f  sample_err %.3f  bal_err %.3f  |w| %.1f  %zu samples, "
        "%.0f us/step\n",
        r.best_dice(), r.seconds_to_best(), r.curve.back().loss, r.curve.back().sample_error,
        r.curve.back().balanced_error, r.curve.back().weight_norm, r.samples,
        1e6 * r.curve.back().seconds / std::max<std::int64_t>(r.steps, 1));
}

void write_csv(const std::string& path, const std::vector<Run>& runs) {
    std::ofstream out(path);
    if (!out) throw std::runtime_error("cannot write CSV '" + path + "'");
    out << "spec,strokes,seconds,loss,sample_error,dice,balanced_error,weight_norm\n";
    for (const auto& r : runs)
        for (const auto& s : r.curve)
            out << r.spec << ',' << r.strokes << ',' << s.seconds << ',' << s.loss << ','
                << s.sample_error << ',' << s.dice << ',' << s.balanced_error << ','
                << s.weight_norm << '\n';
}

std::string base_name(const std::string& path) {
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

// Disks like the brain files': on the three central slices, k inside the truth and k outside,
// half of those within `near` voxels of it.
std::vector<Stroke> phantom_strokes(const LabelVolume& truth, int k, double radius,
                                    std::uint64_t seed) {
    const Dims& d = truth.dims();
    const std::int64_t extent[3] = {d.x, d.y, d.z};
    SplitMix64 rng(seed);
    std::vector<Stroke> strokes;
    for (int axis : {2, 1, 0}) {
        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
        std::vector<std::array<std::int64_t, 3>> inside, near, far;
        for (std::int64_t a = 0; a < extent[u]; ++a)
            for (std::int64_t b = 0; b < extent[v]; ++b) {
                std::array<std::int64_t, 3> p{};
                p[axis] = extent[axis] / 2;
                p[u] = a;
                p[v] = b;
                if (truth.at(p[0], p[1], p[2])) {
                    inside.push_back(p);
                    continue;
                }
                bool close = false;
                for (int da = -4; da <= 4 && !close; ++da)
                    for (int db = -4; db <= 4 && !close; ++db) {
                        auto q = p;
                        q[u] = std::clamp<std::int64_t>(a + da, 0, extent[u] - 1);
                        q[v] = std::clamp<std::int64_t>(b + db, 0, extent[v] - 1);
                        close = truth.at(q[0], q[1], q[2]) != 0;
                    }
                (close ? near : far).push_back(p);
            }
        auto pick = [&](const auto& pool, int n, Paint paint) {
            for (int i = 0; i < n && !pool.empty(); ++i)
                strokes.push_back({axis, pool[rng.below(pool.size())], radius, paint});
        };
        pick(inside, k, Paint::Material);
        pick(near, k / 2, Paint::Background);
        pick(far, k - k / 2, Paint::Background);
    }
    return strokes;
}

struct Dataset {
    std::string name;
    Volume volume;
    LabelVolume truth;
    std::vector<std::pair<std::string, PaintLayer>> paintings;
};

void summarise(const std::string& dataset, const std::vector<Run>& runs,
               const std::vector<std::string>& spec_names, const std::string& headline) {
    std::printf("\n%s summary (mean over stroke files; Dice at 0.5 s, at the end, best, drop):\n",
                dataset.c_str());
    for (const auto& spec : spec_names)
        for (const std::string group : {"K10", "K20"}) {
            std::vector<const Run*> rs;
            for (const auto& r : runs)
                if (r.spec == spec &&
                    (group.empty() || r.strokes.find("_" + group + "_") != std::string::npos))
                    rs.push_back(&r);
            if (rs.empty()) continue;
            double at_half = 0, end = 0, best = 0, to_best = 0, drop = 0;
            for (const Run* r : rs) {
                at_half += r->dice_at(0.5) / rs.size();
                end += r->final_dice() / rs.size();
                best += r->best_dice() / rs.size();
                to_best += r->seconds_to_best() / rs.size();
                drop += (r->best_dice() - r->final_dice()) / rs.size();
            }
            std::printf(
                "  %-10s %-4s n=%zu  dice@0.5s %.3f  dice_end %.3f  best %.3f  "
                "seconds_to_best %.2f  drop_after_best %.3f\n",
                spec.c_str(), group.c_str(), rs.size(), at_half, end, best, to_best, drop);
            if (dataset == "brain" && spec == headline && !group.empty()) {
                const std::string k = group == "K20" ? "k20" : "k10";
                std::printf("figure brain_%s_dice_mean %.4f dice\n", k.c_str(), end);
                if (k == "k20") {
                    std::printf("figure brain_k20_seconds_to_best %.2f s\n", to_best);
                    std::printf("figure brain_k20_dice_drop_after_best %.4f dice\n", drop);
                }
            }
        }
}

int run_main(int argc, char** argv) {
    cli::Program cl("volpaint-bench-error-vs-time",
                    "Dice and losses against training time on scripted strokes.");
    Options o;
    std::string volume_path, truth_path, headline = "paper11", normalisation = "volume",
                                         csv = "error_vs_time.csv";
    double compare_seconds = 0;
    std::vector<std::string> stroke_paths, spec_names;
    int phantom = 0, phantom_seeds = 3;
    TrainingOptions& t = o.training;
    cli::value(cl, "volume", volume_path, "PATH", "volume to classify (brain mode)");
    cli::value(cl, "truth", truth_path, "PATH", "ground-truth mask, voxels > 0 are material");
    cli::repeatable(cl, "strokes", stroke_paths, "PATH", "volpaint-strokes/1 file");
    cli::value(cl, "phantom", phantom, "SIZE", "also run the head phantom of SIZE^3 (0: no)");
    cli::value(cl, "phantom-seeds", phantom_seeds, "N", "phantom paintings (seeds 0..N-1)");
    cli::repeatable(cl, "spec", spec_names, "NAME",
                    "feature spec: value, value_grad, paper11, nbr6, ...");
    cli::value(cl, "headline", headline, "NAME", "the spec whose brain figures are printed");
    cli::value(cl, "seconds", o.seconds, "S", "training seconds per run");
    double learning_rate = 0;  // 0: the optimiser's default
    declare_training_flags(cl, t, learning_rate);
    cli::value(cl, "weight-decay", t.weight_decay, "L2", "L2 on weights");
    cli::value(cl, "interval", o.interval, "S", "seconds of training between evaluations")
        ->check(cli::positive());
    cli::value(cl, "batch", t.batch_size, "N", "mini-batch size")->check(cli::positive());
    cli::value(cl, "average", t.average_steps, "STEPS",
               "export the moving average of the weights over STEPS");
    cli::value(cl, "compare-seconds", compare_seconds, "S",
               "training seconds for specs other than the headline (0: --seconds)")
        ->check(cli::at_least(0));
    cli::value(cl, "normalisation", normalisation, "FROM",
               "volume or samples: the statistics inputs are scaled by")
        ->check(CLI::IsMember({"volume", "samples"}));
    cli::value(cl, "csv", csv, "PATH", "write every evaluation here");
    if (!cl.parse(argc, argv)) return 0;

    apply_learning_rate(learning_rate, t);
    o.normalise_from_samples = normalisation == "samples";
    std::vector<NamedSpec> specs;
    if (spec_names.empty()) spec_names = {"value", "value_grad", "paper11"};
    for (const auto& n : spec_names) specs.push_back({n, spec_by_name(n)});

    std::vector<Dataset> datasets;
    if (!volume_path.empty()) {
        Dataset brain{"brain", load_volume(volume_path), load_mask(truth_path), {}};
        for (const auto& path : stroke_paths) {
            PaintLayer paint(brain.volume.dims());
            paint.apply_all(read_strokes(path).strokes);
            brain.paintings.emplace_back(base_name(path), std::move(paint));
        }
        datasets.push_back(std::move(brain));
    }
    if (phantom > 0) {
        Phantom p = make_head_phantom(phantom, 1);
        Dataset ph{"phantom", std::move(p.volume), std::move(p.truth), {}};
        for (int s = 0; s < phantom_seeds; ++s) {
            PaintLayer paint(ph.volume.dims());
            paint.apply_all(phantom_strokes(ph.truth, 20, std::max(1.0, phantom / 24.0), s));
            ph.paintings.emplace_back("phantom_K20_seed" + std::to_string(s), std::move(paint));
        }
        datasets.push_back(std::move(ph));
    }
    std::printf(
        "training %s, %d hidden, lr %g, batch %d, weight decay %g, input noise %g (position %g), "
        "weight average over %d steps; %.1f s per run, evaluated every %.2f s; classify kernel "
        "%s\n",
        to_string(o.training.optimiser).c_str(), o.training.hidden, o.training.learning_rate,
        o.training.batch_size, o.training.weight_decay, o.training.input_noise,
        o.training.position_noise, o.training.average_steps, o.seconds, o.interval,
        best_kernel_name().c_str());
    std::vector<Run> all;
    for (const auto& ds : datasets) {
        std::printf("\n%s: Dice at 0.1 0.2 0.5 1 2 5 10 s of training\n", ds.name.c_str());
        std::vector<Run> runs;
        for (const auto& spec : specs)
            for (const auto& [name, paint] : ds.paintings) {
                Options spec_options = o;
                if (spec.name != headline && compare_seconds > 0)
                    spec_options.seconds = compare_seconds;
                runs.push_back(
                    train_and_measure(ds.volume, ds.truth, spec, paint, name, spec_options));
                print_curve(runs.back());
                std::fflush(stdout);
            }
        summarise(ds.name, runs, spec_names, headline);
        for (auto& r : runs) r.strokes = ds.name + ":" + r.strokes;
        all.insert(all.end(), runs.begin(), runs.end());
    }
    write_csv(csv, all);
    std::printf("\nwrote %s\n", csv.c_str());
    return 0;
}

}  // namespace
}  // namespace volpaint

int main(int argc, char** argv) {
    return volpaint::run_bench_main("volpaint-bench-error-vs-time", volpaint::run_main, argc, argv);
}
