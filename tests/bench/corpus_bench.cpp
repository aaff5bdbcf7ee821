// The corpus (docs/corpus.md): structures of the Colin27 head painted by a simulated user
// (scripts/strokes/corpus/, made by scripts/strokes/make_corpus_strokes.py). For every stroke
// file: trains one network, scores Dice at p >= 0.5 over the whole volume at a few checkpoints of
// training time (evaluation off the clock) against the mask its "ground_truth" field names, and
// optionally exports the painted samples' and the whole volume's raw feature vectors so a
// reference model (tests/bench/corpus_forest.py) sees exactly the same inputs. Bench-only
// experiments ride along: a per-run position noise or encoding count chosen by
// slice-out cross-validation (--choose-position-noise, --choose-position-frequencies), networks
// averaged (--ensemble) and samples near the other paint weighted more (--boundary-copies). A
// plain main.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/base/cli.h"
#include "common/classify/classify.h"
#include "common/features/feature_spec_text.h"
#include "common/features/features.h"
#include "common/features/normalisation.h"
#include "common/learning/network_trainer.h"
#include "common/learning/training_flags.h"
#include "common/paint/background_prior.h"
#include "common/paint/paint_layer.h"
#include "common/paint/strokes.h"
#include "common/volume/segmentation_score.h"
#include "common/volume/volume_io.h"
#include "tests/bench/bench_main.h"

namespace volpaint {
namespace {

namespace fs = std::filesystem;

// A ground_truth field: "FILE > 0" (voxels above 0) or "FILE in 3,4,5" (atlas voxel values).
LabelVolume load_truth(const std::string& text, const fs::path& templates) {
    const auto above = text.find(" > 0");
    if (above != std::string::npos && above + 4 == text.size())
        return load_mask((templates / text.substr(0, above)).string());
    const auto in = text.find(" in ");
    if (in == std::string::npos)
        throw std::invalid_argument("ground_truth '" + text +
                                    "': want 'FILE > 0' or 'FILE in A,B'");
    std::vector<bool> wanted(256, false);
    std::stringstream list(text.substr(in + 4));
    for (std::string item; std::getline(list, item, ',');) {
        const int label = std::stoi(item);
        if (label < 0 || label > 255) throw std::invalid_argument("label out of range: " + item);
        wanted[label] = true;
    }
    const Volume atlas = load_volume((templates / text.substr(0, in)).string());
    LabelVolume truth(atlas.dims(), atlas.spacing());
    for (std::size_t i = 0; i < truth.data().size(); ++i) {
        const long v = std::lround(atlas.value(i));
        truth.data()[i] = v >= 0 && v < 256 && wanted[v];
    }
    return truth;
}

struct Checkpoint {
    double seconds, dice, balanced_error, loss, sample_error;
    std::int64_t air_material = 0;  // voxels of the air outside the head called material
};

struct Run {
    std::string name, task;
    int k = 0, seed = 0;  // k 0: a drags file (TASK_STYLE_seedS), no disk count
    std::size_t samples = 0;
    std::vector<Checkpoint> curve;
    double dice() const { return curve.back().dice; }
    double best() const {
        double b = 0;
        for (const auto& c : curve) b = std::max(b, c.dice);
        return b;
    }
    // The first checkpoint whose Dice is within 0.005 of the best: when training has arrived.
    double seconds_to_best() const {
        for (const auto& c : curve)
            if (c.dice >= best() - 0.005) return c.seconds;
        return curve.back().seconds;
    }
};

// "hippocampus_K20_seed1.json" -> K 20, seed 1: a disk file. "thalamus_one_slice_seed2.json"
// -> K 0, seed 2: a drags file (scripts/strokes/drags/); the task comes from the file's own field.
void parse_run_name(Run& run) {
    const auto s = run.name.rfind("_seed");
    if (s == std::string::npos)
        throw std::invalid_argument(run.name + ": want TASK_K<k>_seed<s> or TASK_STYLE_seed<s>");
    run.seed = std::stoi(run.name.substr(s + 5));
    const auto k = run.name.rfind("_K");
    const bool disks = k != std::string::npos && k < s &&
                       run.name.find_first_not_of("0123456789", k + 2) == s && s > k + 2;
    run.k = disks ? std::stoi(run.name.substr(k + 2, s - k - 2)) : 0;
}

// The air around the head: voxels of value exactly 0 joined to the volume's faces through other
// value-0 voxels (6-connected). What no one paints as material, and a classifier that calls it
// material has extrapolated by position alone.
std::vector<std::int64_t> outside_air(const Volume& volume) {
    const Dims& d = volume.dims();
    std::vector<float> v(volume.value_count());
    volume.values(0, v);
    std::vector<std::uint8_t> seen(v.size(), 0);
    std::vector<std::int64_t> stack, air;
    const auto visit = [&](std::int64_t x, std::int64_t y, std::int64_t z) {
        if (x < 0 || y < 0 || z < 0 || x >= d.x || y >= d.y || z >= d.z) return;
        const std::int64_t i = (z * d.y + y) * d.x + x;
        if (seen[i] || v[i] != 0.0f) return;
        seen[i] = 1;
        stack.push_back(i);
    };
    for (std::int64_t z = 0; z < d.z; ++z)
        for (std::int64_t y = 0; y < d.y; ++y)
            for (std::int64_t x = 0; x < d.x; ++x)
                if (x == 0 || y == 0 || z == 0 || x == d.x - 1 || y == d.y - 1 || z == d.z - 1)
                    visit(x, y, z);
    while (!stack.empty()) {
        const std::int64_t i = stack.back();
        stack.pop_back();
        air.push_back(i);
        const std::int64_t x = i % d.x, y = (i / d.x) % d.y, z = i / (d.x * d.y);
        visit(x + 1, y, z), visit(x - 1, y, z), visit(x, y + 1, z), visit(x, y - 1, z);
        visit(x, y, z + 1), visit(x, y, z - 1);
    }
    std::sort(air.begin(), air.end());
    return air;
}

struct Options {
    FeatureSpec spec;
    std::vector<std::int64_t> air;  // outside_air of the volume
    TrainingOptions training;
    std::vector<double> checkpoints;
    fs::path export_dir;
    std::vector<double> noise_candidates;  // bench-only experiment: position noise chosen by CV
    double cv_seconds = 0.5;
    std::vector<double> frequency_candidates;  // bench-only: position encodings chosen by CV
    // Bench-only experiment: networks of successive seeds, their probabilities averaged.
    int ensemble = 1;
    // Bench-only experiment: samples within boundary_voxels of the other paint, repeated
    // boundary_copies more times (sample weighting near the paint's class boundary).
    int boundary_copies = 0;
    double boundary_voxels = 0;
};

// The samples of extract_samples, each painted voxel within `radius` voxels of a voxel painted
// with the other paint repeated `copies` more times (a weight of 1 + copies in every epoch).
SampleSet weighted_near_boundary(const SampleSet& samples, const PaintLayer& paint, int copies,
                                 double radius) {
    const Dims& d = paint.dims();
    std::vector<std::array<double, 3>> at;  // each sample's voxel: painted() is the samples' order
    for (const std::int64_t i : paint.painted())
        at.push_back({double(i % d.x), double((i / d.x) % d.y), double(i / (d.x * d.y))});
    const auto near_other_paint = [&](std::size_t i) {
        for (std::size_t j = 0; j < at.size(); ++j) {
            const double dx = at[i][0] - at[j][0], dy = at[i][1] - at[j][1],
                         dz = at[i][2] - at[j][2];
            if (samples.labels[j] != samples.labels[i] &&
                dx * dx + dy * dy + dz * dz <= radius * radius)
                return true;
        }
        return false;
    };
    SampleSet out(samples.inputs);
    std::size_t near = 0;
    for (std::size_t i = 0; i < at.size(); ++i) {
        const bool close = near_other_paint(i);
        near += close;
        for (int c = 0; c <= (close ? copies : 0); ++c)
            out.add(samples.row(i), samples.labels[i] != 0, samples.groups[i]);
    }
    std::printf("    %zu of %zu samples near the other paint\n", near, at.size());
    return out;
}

// Every voxel's raw row through fn(voxel index, row).
template <class Fn>
void for_each_row(const Volume& volume, const FeatureSpec& spec, Fn fn) {
    const auto inputs = spec.inputs();
    const Dims& d = volume.dims();
    std::vector<float> row(inputs.size());
    std::size_t i = 0;
    for (std::int64_t z = 0; z < d.z; ++z)
        for (std::int64_t y = 0; y < d.y; ++y)
            for (std::int64_t x = 0; x < d.x; ++x, ++i) {
                extract_features(volume, inputs, x, y, z, row);
                fn(i, std::span<const float>(row));
            }
}

template <class T>
void write_binary(const fs::path& path, const std::vector<T>& v) {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(T)));
    if (!out) throw std::runtime_error("cannot write " + path.string());
}

// Every voxel's raw feature row, Volume index order: what the reference model predicts over.
void export_volume(const Volume& volume, const FeatureSpec& spec, const fs::path& dir) {
    const std::size_t n = spec.input_count();
    std::vector<float> rows(std::size_t(volume.dims().count()) * n);
    for_each_row(volume, spec, [&](std::size_t i, std::span<const float> row) {
        std::copy(row.begin(), row.end(), rows.begin() + i * n);
    });
    write_binary(dir / "volume.f32", rows);
    const Dims& d = volume.dims();
    const nlohmann::json meta{
        {"dims", {d.x, d.y, d.z}}, {"inputs", n}, {"names", spec.input_names()}};
    std::ofstream(dir / "volume.json") << meta.dump() << '\n';
}

void export_samples(const SampleSet& samples, const std::string& run, const fs::path& dir) {
    write_binary(dir / (run + ".samples.f32"), samples.features);
    write_binary(dir / (run + ".labels.u8"), samples.labels);
}

// The mean probability of the members (one network unless --ensemble).
Checkpoint evaluate(const Volume& volume, const LabelVolume& truth, const Options& o,
                    const std::vector<NetworkTrainer>& members, std::vector<float>& probabilities,
                    double seconds) {
    classify_volume(volume, o.spec, members[0].export_weights(), probabilities);
    std::vector<float> other(members.size() > 1 ? probabilities.size() : 0);
    for (std::size_t m = 1; m < members.size(); ++m) {
        classify_volume(volume, o.spec, members[m].export_weights(), other);
        for (std::size_t i = 0; i < other.size(); ++i) probabilities[i] += other[i];
    }
    for (float& p : probabilities) p /= float(members.size());
    const SegmentationScore seg = score_segmentation(probabilities, truth);
    const SampleScore on_samples = members[0].score();
    std::int64_t air_material = 0;
    for (const std::int64_t i : o.air) air_material += probabilities[std::size_t(i)] >= 0.5f;
    return {seconds, seg.dice, seg.balanced_error, on_samples.loss, on_samples.error, air_material};
}

// Bench-only experiment: the held-out balanced error of training on two painted slices and
// scoring the third, summed over the three, for one recipe (spec and options). A whole slice
// held out is what the network must do everywhere off the painted slices.
double slice_out_error(const Volume& volume, const SampleSet& samples,
                       const std::vector<int>& axis_of_group, const Options& o) {
    using Clock = std::chrono::steady_clock;
    const TrainingOptions& t = o.training;
    double error = 0;
    for (int axis = 0; axis < 3; ++axis) {
        auto on = [&](std::int32_t g) { return axis_of_group[g] == axis; };
        const SampleSet held = samples.filtered(on);
        NetworkTrainer trainer(o.spec, normalisation_from_volume(volume, o.spec), t);
        trainer.set_samples(samples.filtered([&](std::int32_t g) { return !on(g); }));
        if (!trainer.ready() || held.size() == 0) continue;
        const auto end = Clock::now() + std::chrono::duration<double>(o.cv_seconds);
        while (Clock::now() < end)
            for (int i = 0; i < 16; ++i) trainer.step();
        error += trainer.score(held).balanced_error;
    }
    return error;
}

// The candidate whose error(candidate) is least; `fallback` when there are none.
template <class Error>
double least_error(const std::vector<double>& candidates, double fallback, Error error) {
    double best = fallback, lowest = 1e9;
    for (double c : candidates)
        if (const double e = error(c); e < lowest) lowest = e, best = c;
    return best;
}

float chosen_position_noise(const Volume& volume, const SampleSet& samples,
                            const std::vector<int>& axis_of_group, const Options& o) {
    return float(least_error(o.noise_candidates, o.training.position_noise, [&](double c) {
        Options candidate = o;
        candidate.training.position_noise = float(c);
        return slice_out_error(volume, samples, axis_of_group, candidate);
    }));
}

// Bench-only experiment: the number of position encodings of least slice-out error.
int chosen_frequencies(const Volume& volume, const PaintLayer& paint,
                       const std::vector<int>& axis_of_group, const Options& o) {
    return int(least_error(o.frequency_candidates, o.spec.position_frequencies, [&](double c) {
        Options candidate = o;
        candidate.spec.position_frequencies = int(c);
        const SampleSet samples = extract_samples(volume, candidate.spec, paint);
        return slice_out_error(volume, samples, axis_of_group, candidate);
    }));
}

Run train_and_measure(const Volume& volume, const LabelVolume& truth, const SampleSet& samples,
                      Run run, const Options& o) {
    using Clock = std::chrono::steady_clock;
    std::vector<NetworkTrainer> members;
    for (int m = 0; m < o.ensemble; ++m) {
        TrainingOptions t = o.training;
        t.seed += std::uint64_t(m);
        members.emplace_back(o.spec, normalisation_from_volume(volume, o.spec), t);
        members.back().set_samples(samples);
    }
    if (!members[0].ready())
        throw std::runtime_error(run.name + ": " + members[0].cannot_train_reason());
    std::vector<float> probabilities(volume.dims().count());
    Clock::duration trained{};
    for (double target : o.checkpoints) {
        const auto start = Clock::now();
        while (trained + (Clock::now() - start) < std::chrono::duration<double>(target))
            for (int i = 0; i < 16; ++i)  // read the clock less often; members share the time
                for (NetworkTrainer& member : members) member.step();
        trained += Clock::now() - start;
        run.curve.push_back(evaluate(volume, truth, o, members, probabilities,
                                     std::chrono::duration<double>(trained).count()));
    }
    run.samples = samples.size();
    return run;
}

void write_csvs(const std::string& curve_path, const std::string& summary_path,
                const std::vector<Run>& runs) {
    std::ofstream curve(curve_path), summary(summary_path);
    if (!curve || !summary) throw std::runtime_error("cannot write " + curve_path);
    curve << "run,task,k,seed,seconds,dice,balanced_error,loss,sample_error\n";
    summary << "run,task,k,seed,samples,dice,best_dice,seconds_to_best,air_material\n";
    for (const auto& r : runs) {
        for (const auto& c : r.curve)
            curve << r.name << ',' << r.task << ',' << r.k << ',' << r.seed << ',' << c.seconds
                  << ',' << c.dice << ',' << c.balanced_error << ',' << c.loss << ','
                  << c.sample_error << '\n';
        summary << r.name << ',' << r.task << ',' << r.k << ',' << r.seed << ',' << r.samples << ','
                << r.dice() << ',' << r.best() << ',' << r.seconds_to_best() << ','
                << r.curve.back().air_material << '\n';
    }
}

// Per task, the mean over seeds of the final Dice; tasks in first-seen order.
std::vector<std::pair<std::string, double>> task_means(const std::vector<Run>& runs, int k) {
    std::vector<std::pair<std::string, double>> out;
    std::map<std::string, std::pair<double, int>> sums;
    for (const auto& r : runs) {
        if (r.k != k) continue;
        if (!sums.count(r.task)) out.emplace_back(r.task, 0.0);
        sums[r.task].first += r.dice();
        ++sums[r.task].second;
    }
    for (auto& [task, mean] : out) mean = sums[task].first / sums[task].second;
    return out;
}

// "corpus_k20" for the disk files of K 20, "corpus_drags" for the drags files.
std::string figure_prefix(int k) {
    return k == 0 ? "corpus_drags" : "corpus_k" + std::to_string(k);
}

void print_figures(const std::vector<Run>& runs, std::size_t air_voxels) {
    for (int k : {10, 20, 0}) {
        const auto means = task_means(runs, k);
        if (means.empty()) continue;
        const std::string prefix = figure_prefix(k);
        double mean = 0, slowest = 0;
        for (const auto& [task, dice] : means) {
            mean += dice / means.size();
            if (k != 10)
                std::printf("figure %s_dice_%s %.4f dice\n", prefix.c_str(), task.c_str(), dice);
        }
        std::int64_t air_material = 0;
        std::size_t air_runs = 0;
        for (const auto& r : runs)
            if (r.k == k) {
                slowest = std::max(slowest, r.seconds_to_best());
                air_material += r.curve.back().air_material;
                ++air_runs;
            }
        std::printf("figure %s_dice_mean %.4f dice\n", prefix.c_str(), mean);
        std::printf("figure %s_seconds_to_best_max %.2f s\n", prefix.c_str(), slowest);
        if (air_voxels > 0)
            std::printf("figure %s_air_material %.6f share\n", prefix.c_str(),
                        double(air_material) / double(air_voxels * air_runs));
    }
}

std::vector<std::string> stroke_files(std::vector<std::string> files,
                                      const std::vector<std::string>& corpus_dirs) {
    for (const std::string& dir : corpus_dirs)
        for (const auto& e : fs::directory_iterator(dir))
            if (e.path().extension() == ".json") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

// "1,3" -> {1, 3}.
std::vector<double> parse_numbers(const std::string& text) {
    std::vector<double> out;
    std::stringstream list(text);
    for (std::string item; std::getline(list, item, ',');) out.push_back(std::stod(item));
    return out;
}

std::vector<double> parse_checkpoints(const std::string& text) {
    const std::vector<double> out = parse_numbers(text);
    if (out.empty() || !std::is_sorted(out.begin(), out.end()) || out.front() <= 0)
        throw std::invalid_argument("--checkpoints: increasing positive seconds, e.g. 1,3");
    return out;
}

// paper11 and paper11_sq as the other benches name them, else a trainer --features text.
FeatureSpec spec_by_name(const std::string& name) {
    if (name == "paper11") return FeatureSpec::paper_scalar();
    if (name == "paper11_sq") return FeatureSpec::paper_squared_scalar();
    return parse_feature_spec(name);
}

// The text-valued flags, parsed after the command line.
struct CorpusFlags {
    std::string volume, templates, spec = "recommended", checkpoints = "1,3", export_dir;
    std::string noise_candidates, frequency_candidates;
    std::vector<std::string> corpus, strokes;
    int position_frequencies = 0;
    double learning_rate = 0;  // 0: the optimiser's default
    std::string csv = "corpus_curve.csv", summary = "corpus_network.csv";
};

void declare_corpus_flags(cli::Program& cl, CorpusFlags& f, Options& o) {
    cli::value(cl, "volume", f.volume, "PATH", "the volume (ch2.nii.gz)");
    cli::value(cl, "templates", f.templates, "DIR", "where ground_truth files (ch2bet, aal) are");
    cli::repeatable(cl, "corpus", f.corpus, "DIR", "every *.json stroke file in DIR");
    cli::repeatable(cl, "strokes", f.strokes, "PATH", "one more stroke file");
    cli::value(cl, "spec", f.spec, "NAME",
               "feature spec: paper11, paper11_sq or a --features list");
    cli::value(cl, "checkpoints", f.checkpoints, "S,S",
               "training seconds at which Dice is measured; the last is final");
    cli::value(cl, "export", f.export_dir, "DIR",
               "write raw feature rows for the reference model here");
    cli::value(cl, "choose-position-noise", f.noise_candidates, "S,S",
               "experiment: per run, the position noise of least slice-out error");
    cli::value(cl, "choose-position-frequencies", f.frequency_candidates, "N,N",
               "experiment: per run, the position encodings of least slice-out error");
    cli::value(cl, "cv-seconds", o.cv_seconds, "S", "training seconds per slice-out fit");
    cli::value(cl, "position-frequencies", f.position_frequencies, "N",
               "sin/cos position encodings at N octaves added");
    cli::value(cl, "ensemble", o.ensemble, "N",
               "experiment: N networks (seeds seed .. seed + N - 1) share the training time, "
               "their probabilities averaged")
        ->check(cli::positive());
    cli::value(cl, "boundary-copies", o.boundary_copies, "N",
               "experiment: samples near the other paint repeated N more times")
        ->check(cli::at_least(0));
    cli::value(cl, "boundary-voxels", o.boundary_voxels, "D",
               "experiment: 'near' for --boundary-copies, in voxels");
    cli::value(cl, "csv", f.csv, "PATH", "every checkpoint of every run");
    cli::value(cl, "summary", f.summary, "PATH", "one line per run");
    declare_training_flags(cl, o.training, f.learning_rate);
    cli::value(cl, "weight-decay", o.training.weight_decay, "L2", "L2 on weights");
}

int run_main(int argc, char** argv) {
    cli::Program cl("volpaint-bench-corpus", "Dice on the Colin27 corpus of painted structures.");
    Options o;
    o.boundary_voxels = 4;
    CorpusFlags f;
    declare_corpus_flags(cl, f, o);
    if (!cl.parse(argc, argv)) return 0;

    apply_learning_rate(f.learning_rate, o.training);
    o.spec = spec_by_name(f.spec);
    o.checkpoints = parse_checkpoints(f.checkpoints);
    o.export_dir = f.export_dir;
    if (f.position_frequencies > 0) o.spec.position_frequencies = f.position_frequencies;
    o.spec.validate();
    if (!f.noise_candidates.empty()) o.noise_candidates = parse_numbers(f.noise_candidates);
    if (!f.frequency_candidates.empty()) {
        o.frequency_candidates = parse_numbers(f.frequency_candidates);
        if (!o.export_dir.empty())
            throw std::invalid_argument("--choose-position-frequencies: no --export (one spec)");
    }
    const Volume volume = load_volume(f.volume);
    o.air = outside_air(volume);
    const fs::path templates =
        f.templates.empty() ? fs::path(f.volume).parent_path() : fs::path(f.templates);
    const TrainingOptions& t = o.training;
    std::printf(
        "spec %s (%d inputs), %d hidden, lr %g, weight decay %g, noise %g on intensity, "
        "%g on position, position jitter %g, box margin %g, background prior margin %g share %g; "
        "checkpoints %s s; classify kernel "
        "%s\n",
        f.spec.c_str(), o.spec.input_count(), t.hidden, t.learning_rate, t.weight_decay,
        t.input_noise, t.position_noise, t.position_jitter, t.position_box_margin,
        t.background_prior_margin, t.background_prior_share, f.checkpoints.c_str(),
        best_kernel_name().c_str());
    if (!o.export_dir.empty()) {
        fs::create_directories(o.export_dir);
        export_volume(volume, o.spec, o.export_dir);
    }
    std::map<std::string, LabelVolume> truths;  // by ground_truth text
    std::vector<Run> runs;
    for (const auto& path : stroke_files(f.strokes, f.corpus)) {
        const StrokeFile file = read_strokes(path);
        check_strokes(file, volume.dims(), path);
        if (!truths.count(file.ground_truth)) {
            truths[file.ground_truth] = load_truth(file.ground_truth, templates);
            if (!o.export_dir.empty())
                write_binary(o.export_dir / (file.task + ".truth.u8"),
                             truths[file.ground_truth].data());
        }
        Run run;
        run.name = fs::path(path).stem().string();
        run.task = file.task;
        parse_run_name(run);
        PaintLayer paint(volume.dims());
        paint.apply_all(file.strokes);
        std::vector<int> axis_of_group;
        for (const Stroke& st : file.strokes) axis_of_group.push_back(st.axis);
        Options run_options = o;
        if (!o.frequency_candidates.empty()) {
            run_options.spec.position_frequencies =
                chosen_frequencies(volume, paint, axis_of_group, o);
            std::printf("  %-28s %d position frequencies chosen\n", run.name.c_str(),
                        run_options.spec.position_frequencies);
        }
        SampleSet samples = extract_samples(volume, run_options.spec, paint);
        if (o.boundary_copies > 0)
            samples = weighted_near_boundary(samples, paint, o.boundary_copies, o.boundary_voxels);
        if (!o.noise_candidates.empty()) {
            run_options.training.position_noise =
                chosen_position_noise(volume, samples, axis_of_group, run_options);
            std::printf("  %-28s position noise %g chosen\n", run.name.c_str(),
                        run_options.training.position_noise);
        }
        // As the engine trains: the paint's samples, then the background prior's.
        samples =
            BackgroundPrior(volume, run_options.spec, run_options.training.background_prior_margin,
                            run_options.training.background_prior_share)
                .with_prior(samples);
        // The forest trains on the same rows as the network, the prior's included.
        if (!o.export_dir.empty()) export_samples(samples, run.name, o.export_dir);
        runs.push_back(
            train_and_measure(volume, truths[file.ground_truth], samples, run, run_options));
        const Run& r = runs.back();
        std::printf("  %-28s %6zu samples  dice", r.name.c_str(), r.samples);
        for (const auto& c : r.curve) std::printf(" %.3f@%.1fs", c.dice, c.seconds);
        std::printf("  bal_err %.3f  sample_err %.3f  air_material %lld\n",
                    r.curve.back().balanced_error, r.curve.back().sample_error,
                    static_cast<long long>(r.curve.back().air_material));
        std::fflush(stdout);
    }
    write_csvs(f.csv, f.summary, runs);
    print_figures(runs, o.air.size());
    return 0;
}

}  // namespace
}  // namespace volpaint

int main(int argc, char** argv) {
    return volpaint::run_bench_main("volpaint-bench-corpus", volpaint::run_main, argc, argv);
}
