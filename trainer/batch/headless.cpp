#include "trainer/batch/headless.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

#include "common/base/png_writer.h"
#include "common/classify/classify.h"
#include "common/features/features.h"
#include "common/volume/segmentation_score.h"
#include "common/volume/volume_io.h"
#include "common/volume/volume_summary.h"
#include "trainer/batch/exports.h"
#include "trainer/batch/mask_strokes.h"
#include "trainer/batch/progress_reporter.h"
#include "trainer/batch/stroke_script.h"
#include "trainer/engine/engine.h"
#include "trainer/engine/slice_image.h"

namespace volpaint {

namespace {

using Clock = std::chrono::steady_clock;

struct ErrorRow {
    std::string material;
    double seconds = 0;
    std::int64_t steps = 0;
    double loss = 0, sample_error = 0, dice = -1, balanced_error = -1;
};

ErrorRow evaluate(Engine& engine, const LabelVolume* truth, double seconds) {
    const TrainingStatus status = engine.status();
    ErrorRow row{.material = engine.live().style.name,
                 .seconds = seconds,
                 .steps = status.steps,
                 .loss = status.batch_loss};
    if (!engine.live().weights) return row;
    const WeightSet& w = *engine.live().weights;
    const auto& paint = engine.live().paint;
    // The painted voxels alone, through the reference network: classifying a whole 512^3 volume
    // at each row of the table cost 3 minutes of a 4 s training run. Dice needs it all.
    std::vector<float> p;
    if (truth) p = engine.classify_volume(engine.materials().size() - 1);
    if (!truth && !engine.voxels().held()) {  // the painted voxels' own rows, in pieces
        const SampleSet rows = engine.painted_samples();
        std::int64_t wrong = 0;
        for (std::size_t i = 0; i < rows.size(); ++i)
            wrong += (w.evaluate(rows.row(i)) >= 0.5f) != (rows.labels[i] != 0);
        row.sample_error = rows.size() ? double(wrong) / double(rows.size()) : 0;
        return row;
    }
    const auto inputs = engine.spec().inputs();
    std::vector<float> features(inputs.size());
    std::int64_t wrong = 0, painted = 0;
    for (const std::int64_t i : paint.painted()) {
        const std::int64_t x = i % paint.dims().x, y = (i / paint.dims().x) % paint.dims().y,
                           z = i / (paint.dims().x * paint.dims().y);
        const bool material = paint.at(x, y, z) == Paint::Material;
        float probability = 0;
        if (truth) {
            probability = p[static_cast<std::size_t>(i)];
        } else {
            extract_features(engine.volume(), inputs, x, y, z, features, w.box);
            probability = w.evaluate(features);
        }
        wrong += (probability >= 0.5f) != material;
        ++painted;
    }
    row.sample_error = painted ? double(wrong) / double(painted) : 0;
    if (truth) {
        const SegmentationScore s = score_segmentation(p, *truth);
        row.dice = s.dice;
        row.balanced_error = s.balanced_error;
    }
    return row;
}

void print_row(const ErrorRow& r) {
    if (r.dice >= 0)
        std::printf(
            "  %-12s %6.2f s %8lld steps  loss %.4f  sample error %.4f  Dice %.4f  balanced error "
            "%.4f\n",
            r.material.c_str(), r.seconds, static_cast<long long>(r.steps), r.loss, r.sample_error,
            r.dice, r.balanced_error);
    else
        std::printf("  %-12s %6.2f s %8lld steps  loss %.4f  sample error %.4f\n",
                    r.material.c_str(), r.seconds, static_cast<long long>(r.steps), r.loss,
                    r.sample_error);
}

// A run that could not train a material has failed: its exports and served weights would be
// missing or meaningless, so the caller must not see success (the process exits non-zero).
void fail_if_untrainable(Engine& engine) {
    const std::string reason = engine.status().cannot_train_reason;
    if (!reason.empty())
        throw std::runtime_error("material '" + engine.live().style.name +
                                 "' could not be trained: " + reason);
}

// Trains the live material for `seconds` of training time; evaluation pauses the clock.
void train_live(Engine& engine, const HeadlessOptions& options, double seconds,
                const LabelVolume* truth, std::vector<ErrorRow>& table,
                const WeightsListener& listener) {
    {
        ProgressStep handing_over("handing samples to training");
        engine.pause_training();  // returns once the loop holds every stroke's samples
    }
    fail_if_untrainable(engine);  // no material or no background samples: nothing to train
    ProgressStep progress("training " + engine.live().style.name);
    double trained = 0;
    double next_sample = options.sample_interval;
    engine.start_training();
    auto started = Clock::now();
    while (trained < seconds) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        if (engine.refresh_weights() && listener) listener(engine);
        const double now = trained + std::chrono::duration<double>(Clock::now() - started).count();
        progress.update(now / seconds);
        if (now < next_sample && now < seconds) continue;
        engine.pause_training();
        trained = now;
        engine.refresh_weights();
        if (listener) listener(engine);
        fail_if_untrainable(engine);  // e.g. training diverged repeatedly
        table.push_back(evaluate(engine, truth, trained));
        progress.make_room();
        print_row(table.back());
        next_sample = trained + options.sample_interval;
        if (trained >= seconds) break;
        engine.start_training();
        started = Clock::now();
    }
    engine.pause_training();
}

// The corrective loop: each round the simulated user looks at the classification and paints,
// then training goes on warm (from the current weights) for round_seconds.
void run_corrective_rounds(Engine& engine, const HeadlessOptions& options, const LabelVolume& truth,
                           std::vector<ErrorRow>& table, const WeightsListener& listener) {
    const char* user =
        options.simulated_user.kind == SimulatedUserKind::Errors ? "errors" : "suggestions";
    std::printf("corrective round 0 (%s): Dice %.4f\n", user, table.back().dice);
    SimulatedUser simulated(engine, truth, options.simulated_user);
    for (int round = 1; round <= options.simulate_rounds; ++round) {
        const RoundPainted painted = simulated.paint_round(engine);
        train_live(engine, options, options.round_seconds, &truth, table, listener);
        const auto& at = painted.slices;
        std::printf(
            "corrective round %d (%s): %d disks on slices x %lld y %lld z %lld, %lld voxels "
            "painted, Dice %.4f\n",
            round, user, painted.disks, static_cast<long long>(at[0]),
            static_cast<long long>(at[1]), static_cast<long long>(at[2]),
            static_cast<long long>(painted.voxels), table.back().dice);
    }
}

// The corrective loop scores against the ground truth of the one material it paints.
void check_corrective_inputs(const HeadlessOptions& options,
                             const std::vector<StrokeScript>& scripts) {
    if (options.simulate_rounds <= 0) return;
    if (options.ground_truth.empty())
        throw std::invalid_argument("--simulate-rounds needs --ground-truth MASK");
    const SimulatedUserOptions& user = options.simulated_user;
    if (user.disks_per_slice < 0 || !(user.disk_radius >= 0) || !(options.round_seconds >= 0))
        throw std::invalid_argument(
            "--round-disks, --round-radius and --round-seconds must not be negative");
    for (const StrokeScript& s : scripts)
        if (s.material != scripts.front().material)
            throw std::invalid_argument("--simulate-rounds paints one material; " + s.path +
                                        " starts another ('" + s.material + "')");
}

void write_csv(const std::string& path, const std::vector<ErrorRow>& table) {
    std::ofstream out(path);
    if (!out) throw std::runtime_error(path + ": cannot write the error table");
    out << "material,seconds,steps,loss,sample_error,dice,balanced_error\n";
    for (const auto& r : table)
        out << r.material << ',' << r.seconds << ',' << r.steps << ',' << r.loss << ','
            << r.sample_error << ',' << (r.dice >= 0 ? std::to_string(r.dice) : "") << ','
            << (r.balanced_error >= 0 ? std::to_string(r.balanced_error) : "") << '\n';
}

void paint_script(Engine& engine, const StrokeScript& script) {
    ProgressStep progress("painting " + script.path);
    const auto& strokes = script.file.strokes;
    for (std::size_t i = 0; i < strokes.size(); ++i) {
        try {
            engine.paint(strokes[i]);
        } catch (const std::invalid_argument& e) {  // past a limit: name the file and stroke
            throw StrokeError(script.path + ": stroke " + std::to_string(i) + ": " + e.what());
        }
        progress.update(double(i + 1) / double(strokes.size()));
    }
}

// Output files may name folders that do not exist yet.
void make_parent_folder(const std::string& path) {
    const auto parent = std::filesystem::path(path).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
}

}  // namespace

std::unique_ptr<Engine> run_headless(const HeadlessOptions& options,
                                     const WeightsListener& listener) {
    for (const std::string* out :
         {&options.error_csv, &options.export_probability, &options.export_labels,
          &options.export_weights, &options.export_mesh})
        if (!out->empty()) make_parent_folder(*out);
    // Over the memory budget it is read in pieces, as the window reads it; what needs the whole
    // volume classified (a ground truth's Dice, the simulated user) needs it held.
    EngineVolume volume = open_engine_volume(options.volume, options.load);
    std::printf("%s\n", describe(volume).c_str());
    std::optional<LabelVolume> truth;
    if (!options.ground_truth.empty()) {
        if (!volume.held())
            throw std::runtime_error(options.ground_truth +
                                     ": a ground truth is scored against the whole volume "
                                     "classified, and " +
                                     options.volume +
                                     " is read in pieces (over the memory budget; raise "
                                     "--memory-budget to hold it)");
        truth = load_mask(options.ground_truth, options.load);
        if (truth->dims() != volume.dims())
            throw std::runtime_error(options.ground_truth + ": ground truth grid " +
                                     to_string(truth->dims()) + " differs from the volume's " +
                                     to_string(volume.dims()));
    }
    if (options.strokes.empty() && options.paint_from.empty())
        throw std::runtime_error("headless mode needs a --strokes file or --paint-from MASK");
    std::vector<StrokeScript> scripts;
    for (const auto& path : options.strokes) {
        scripts.push_back(read_stroke_script(path));
        check_strokes(scripts.back().file, volume.dims(), path);
    }
    check_material_count(scripts);
    check_painted_voxels(scripts, volume.dims());
    check_corrective_inputs(options, scripts);

    auto engine = std::make_unique<Engine>(volume, options.spec, options.training);
    // Tell the listener at once, so a server it starts listens (or fails to) before training.
    if (listener) listener(*engine);
    // The ground truth belongs to the first material; later ones train without a score.
    const auto truth_of_live = [&]() -> const LabelVolume* {
        return engine->materials().size() == 1 && truth ? &*truth : nullptr;
    };
    std::vector<ErrorRow> table;
    if (!scripts.empty()) engine->set_style(0, scripts.front().style_for({}));
    if (!options.paint_from.empty())
        engine->paint(strokes_from_mask_file(options.paint_from, volume.dims(), options.load),
                      false);
    for (const StrokeScript& script : scripts) {
        if (script.material != engine->live().style.name) {
            train_live(*engine, options, options.train_seconds, truth_of_live(), table, listener);
            engine->add_material(script.style_for(engine->colours()));
            if (listener) listener(*engine);
        }
        paint_script(*engine, script);
        std::printf("%s: %zu strokes for material '%s'\n", script.path.c_str(),
                    script.file.strokes.size(), script.material.c_str());
    }
    std::printf("training: %d inputs, %d hidden, %.1f s per material\n",
                engine->spec().input_count(), options.training.hidden, options.train_seconds);
    train_live(*engine, options, options.train_seconds, truth_of_live(), table, listener);
    if (options.simulate_rounds > 0)
        run_corrective_rounds(*engine, options, *truth, table, listener);

    if (!options.error_csv.empty()) {
        write_csv(options.error_csv, table);
        std::printf("wrote %s\n", options.error_csv.c_str());
    }
    NamedProgress exporting("exporting");
    const ExportSource source = export_source(*engine);
    if (!options.export_probability.empty())
        export_probabilities(source, options.export_probability, std::ref(exporting));
    if (!options.export_labels.empty())
        export_labels(source, options.export_labels, std::ref(exporting));
    if (!options.export_slices.empty()) export_slices(*engine, options.export_slices);
    if (!options.export_weights.empty()) export_weights(source, options.export_weights);
    if (!options.export_mesh.empty())
        export_meshes(source, options.export_mesh, std::ref(exporting));
    return engine;
}

}  // namespace volpaint
