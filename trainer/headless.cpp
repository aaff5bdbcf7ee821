#include "trainer/headless.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>

#include "common/classify.h"
#include "common/png_writer.h"
#include "common/segmentation_score.h"
#include "common/volume_io.h"
#include "common/volume_summary.h"
#include "trainer/engine.h"
#include "trainer/slice_image.h"
#include "trainer/stroke_script.h"

namespace volpaint {

namespace {

using Clock = std::chrono::steady_clock;

struct ErrorRow {
    std::string material;
    double seconds = 0;
    std::int64_t steps = 0;
    double loss = 0, sample_error = 0, dice = -1, balanced_error = -1;
};

std::vector<float> classify_whole(const Engine& engine, std::size_t material) {
    std::vector<float> p(static_cast<std::size_t>(engine.volume().dims().count()));
    classify_volume(engine.volume(), engine.spec(), *engine.materials().at(material).weights, p);
    return p;
}

ErrorRow evaluate(Engine& engine, const LabelVolume* truth, double seconds) {
    const TrainingStatus status = engine.status();
    ErrorRow row{.material = engine.live().style.name,
                 .seconds = seconds,
                 .steps = status.steps,
                 .loss = status.batch_loss};
    if (!engine.live().weights) return row;
    const std::vector<float> p = classify_whole(engine, engine.materials().size() - 1);
    const auto& paint = engine.live().paint;
    std::int64_t wrong = 0, painted = 0;
    for (const std::int64_t i : paint.painted()) {
        const std::int64_t x = i % paint.dims().x, y = (i / paint.dims().x) % paint.dims().y,
                           z = i / (paint.dims().x * paint.dims().y);
        const bool material = paint.at(x, y, z) == Paint::Material;
        wrong += (p[static_cast<std::size_t>(i)] >= 0.5f) != material;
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

// Trains the live material for `seconds` of training time; evaluation pauses the clock.
void train_live(Engine& engine, const HeadlessOptions& options, const LabelVolume* truth,
                std::vector<ErrorRow>& table, const WeightsListener& listener) {
    if (!engine.status().cannot_train_reason.empty() && engine.live().strokes.empty()) return;
    double trained = 0;
    double next_sample = options.sample_interval;
    engine.start_training();
    auto started = Clock::now();
    while (trained < options.train_seconds) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        if (engine.refresh_weights() && listener) listener(engine);
        const double now = trained + std::chrono::duration<double>(Clock::now() - started).count();
        if (now < next_sample && now < options.train_seconds) continue;
        engine.pause_training();
        trained = now;
        engine.refresh_weights();
        if (listener) listener(engine);
        const std::string reason = engine.status().cannot_train_reason;
        if (!reason.empty()) {
            std::printf("  %s: cannot train: %s\n", engine.live().style.name.c_str(),
                        reason.c_str());
            return;
        }
        table.push_back(evaluate(engine, truth, trained));
        print_row(table.back());
        next_sample = trained + options.sample_interval;
        if (trained >= options.train_seconds) break;
        engine.start_training();
        started = Clock::now();
    }
    engine.pause_training();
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

std::string with_suffix(const std::string& path, const std::string& suffix) {
    for (const char* ext : {".nii.gz", ".nii"})
        if (path.ends_with(ext))
            return path.substr(0, path.size() - std::strlen(ext)) + suffix + ext;
    return path + suffix;
}

Volume probability_volume(const Engine& engine, std::size_t material) {
    Volume v(engine.volume().dims(), 1, engine.volume().spacing());
    v.orientation = engine.volume().orientation;
    v.data() = classify_whole(engine, material);
    return v;
}

void export_probabilities(const Engine& engine, const std::string& path) {
    const auto& ms = engine.materials();
    for (std::size_t m = 0; m < ms.size(); ++m) {
        if (!ms[m].weights) continue;
        const std::string out = m == 0 ? path : with_suffix(path, "-" + ms[m].style.name);
        write_nifti(out, probability_volume(engine, m));
        std::printf("wrote %s (probability of %s)\n", out.c_str(), ms[m].style.name.c_str());
    }
}

void export_labels(const Engine& engine, const std::string& path) {
    LabelVolume labels(engine.volume().dims(), engine.volume().spacing());
    labels.orientation = engine.volume().orientation;
    std::vector<float> best(labels.data().size(), 0.5f);
    for (std::size_t m = 0; m < engine.materials().size(); ++m) {
        if (!engine.materials()[m].weights) continue;
        const auto p = classify_whole(engine, m);
        for (std::size_t i = 0; i < p.size(); ++i)
            if (p[i] >= best[i]) {
                best[i] = p[i];
                labels.data()[i] = static_cast<std::uint8_t>(m + 1);
            }
    }
    write_nifti(path, labels);
    std::printf("wrote %s (labels: 0 none, k = material k)\n", path.c_str());
}

// The slice each axis was painted on first, or the middle one.
std::int64_t slice_to_show(const PaintedMaterial& m, const Dims& d, int axis) {
    for (const Stroke& s : m.strokes)
        if (s.axis == axis) return s.center[axis];
    const std::int64_t n[3] = {d.x, d.y, d.z};
    return n[axis] / 2;
}

void export_slices(const Engine& engine, const std::string& folder) {
    std::filesystem::create_directories(folder);
    const Dims d = engine.volume().dims();
    for (std::size_t m = 0; m < engine.materials().size(); ++m) {
        const PaintedMaterial& mat = engine.materials()[m];
        if (!mat.weights) continue;
        for (int axis = 0; axis < 3; ++axis) {
            const std::int64_t index = slice_to_show(mat, d, axis);
            const auto [w, h] = slice_size(d, axis);
            std::vector<float> p(static_cast<std::size_t>(w * h));
            engine.classify_slice(m, axis, index, p);
            const RgbImage image = side_by_side(
                {grey_slice(engine.volume(), &mat.paint, axis, index, engine.display_range()),
                 with_colour_bar(probability_slice(p, d, axis))});
            const std::string path = folder + "/" + mat.style.name + "_axis" +
                                     std::to_string(axis) + "_" + std::to_string(index) + ".png";
            write_png_rgb(path, image.width, image.height, image.rgb);
            std::printf("wrote %s\n", path.c_str());
        }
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
         {&options.error_csv, &options.export_probability, &options.export_labels})
        if (!out->empty()) make_parent_folder(*out);
    auto volume = std::make_shared<Volume>(load_volume(options.volume));
    std::printf("%s\n", describe(*volume).c_str());
    std::optional<LabelVolume> truth;
    if (!options.ground_truth.empty()) {
        truth = load_mask(options.ground_truth);
        if (truth->dims() != volume->dims())
            throw std::runtime_error(options.ground_truth +
                                     ": ground truth grid differs from the volume's");
    }
    if (options.strokes.empty())
        throw std::runtime_error("headless mode needs at least one --strokes file");
    std::vector<StrokeScript> scripts;
    for (const auto& path : options.strokes) scripts.push_back(read_stroke_script(path, 0));

    auto engine = std::make_unique<Engine>(volume, options.spec, options.training);
    std::vector<ErrorRow> table;
    for (std::size_t i = 0; i < scripts.size(); ++i) {
        StrokeScript& script = scripts[i];
        const bool first = i == 0;
        if (!first && script.style.name != engine->live().style.name) {
            train_live(*engine, options,
                       engine->materials().size() == 1 && truth ? &*truth : nullptr, table,
                       listener);
            if (!script.style_given)
                script.style = default_style(engine->materials().size(), script.style.name);
            engine->add_material(script.style);
            if (listener) listener(*engine);
        } else if (first) {
            if (!script.style_given) script.style = default_style(0, script.style.name);
            engine->set_style(0, script.style);
        }
        for (const Stroke& s : script.file.strokes) engine->paint(s);
        std::printf("%s: %zu strokes for material '%s'\n", script.path.c_str(),
                    script.file.strokes.size(), script.style.name.c_str());
    }
    std::printf("training: %d inputs, %d hidden, %.1f s per material\n",
                engine->spec().input_count(), options.training.hidden, options.train_seconds);
    train_live(*engine, options, engine->materials().size() == 1 && truth ? &*truth : nullptr,
               table, listener);

    if (!options.error_csv.empty()) {
        write_csv(options.error_csv, table);
        std::printf("wrote %s\n", options.error_csv.c_str());
    }
    if (!options.export_probability.empty())
        export_probabilities(*engine, options.export_probability);
    if (!options.export_labels.empty()) export_labels(*engine, options.export_labels);
    if (!options.export_slices.empty()) export_slices(*engine, options.export_slices);
    return engine;
}

}  // namespace volpaint
