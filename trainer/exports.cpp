#include "trainer/exports.h"

#include <cstdio>
#include <filesystem>

#include "common/base/png_writer.h"
#include "common/mesh/surface_mesh.h"
#include "common/session/weight_set_io.h"
#include "common/volume/volume_io.h"
#include "trainer/engine.h"
#include "trainer/label_tables.h"
#include "trainer/output_names.h"
#include "trainer/slice_image.h"

namespace volpaint {

namespace {

std::string with_suffix(const std::string& path, const std::string& suffix) {
    const auto [stem, ext] = split_extension(path);
    return stem + suffix + ext;
}

Volume probability_volume(const Engine& engine, std::size_t material) {
    // Built around the classified voxels: a zero-filled volume to assign them to would cost a
    // pass over 512 MiB at 512^3.
    Volume v(engine.volume().dims(), 1, engine.volume().spacing(),
             engine.classify_volume(material));
    v.orientation = engine.volume().orientation;
    return v;
}

// The slice each axis was painted on first, or the middle one.
std::int64_t slice_to_show(const PaintedMaterial& m, const Dims& d, int axis) {
    for (const Stroke& s : m.strokes)
        if (s.axis == axis) return s.center[axis];
    const std::int64_t n[3] = {d.x, d.y, d.z};
    return n[axis] / 2;
}

}  // namespace

void export_probabilities(const Engine& engine, const std::string& path,
                          const ExportProgress& progress) {
    const auto& ms = engine.materials();
    for (std::size_t m = 0; m < ms.size(); ++m) {
        if (!ms[m].weights) continue;
        const std::string out = m == 0 ? path : with_suffix(path, "-" + ms[m].style.name);
        if (progress) progress(out, 0.0);
        NiftiWriteOptions options;
        if (progress) options.progress = [&](double f) { progress(out, f); };
        write_nifti(out, probability_volume(engine, m), options);
        std::printf("wrote %s (probability of %s)\n", out.c_str(), ms[m].style.name.c_str());
    }
}

void export_labels(const Engine& engine, const std::string& path, const ExportProgress& progress) {
    if (progress) progress(path, 0.0);
    LabelVolume labels(engine.volume().dims(), engine.volume().spacing());
    labels.orientation = engine.volume().orientation;
    std::vector<float> best(labels.data().size(), 0.5f);
    std::vector<LabelEntry> entries;
    for (std::size_t m = 0; m < engine.materials().size(); ++m) {
        if (!engine.materials()[m].weights) continue;
        const MaterialStyle& style = engine.materials()[m].style;
        entries.push_back({.value = int(m + 1), .name = style.name, .colour = style.colour});
        const auto p = engine.classify_volume(m);
        for (std::size_t i = 0; i < p.size(); ++i)
            if (p[i] >= best[i]) {
                best[i] = p[i];
                labels.data()[i] = static_cast<std::uint8_t>(m + 1);
            }
    }
    write_nifti(path, labels, [&](double f) {
        if (progress) progress(path, f);
    });
    const auto tables = write_label_tables(path, entries);
    std::printf("wrote %s (labels: 0 none, k = material k; names and colours in %s, %s)\n",
                path.c_str(), tables[0].c_str(), tables[1].c_str());
}

void export_meshes(const Engine& engine, const std::string& path) {
    const auto& ms = engine.materials();
    const Volume& v = engine.volume();
    for (std::size_t m = 0; m < ms.size(); ++m) {
        if (!ms[m].weights) continue;
        const std::string out = m == 0 ? path : with_suffix(path, "-" + ms[m].style.name);
        const OpacityRamp& ramp = ms[m].style.ramp;
        const MeshSummary s = write_surface_mesh(out, engine.classify_volume(m), v.dims(),
                                                 voxel_to_world(v.orientation, v.spacing()),
                                                 {.threshold = 0.5f * (ramp.lo + ramp.hi)});
        std::printf("wrote %s (surface of %s at p = %.2f: %lld triangles)\n", out.c_str(),
                    ms[m].style.name.c_str(), 0.5 * (ramp.lo + ramp.hi),
                    static_cast<long long>(s.triangles));
    }
}

void export_weights(const Engine& engine, const std::string& path) {
    std::vector<WeightSet> sets;
    std::vector<MaterialStyle> styles;
    for (const PaintedMaterial& m : engine.materials()) {
        if (!m.weights) continue;
        sets.push_back(*m.weights);
        styles.push_back(m.style);
    }
    save_weights_json(path, sets, engine.spec(), styles);
    std::printf("wrote %s (weights of %zu materials)\n", path.c_str(), sets.size());
}

void export_slices(const Engine& engine, const std::string& folder,
                   const std::optional<std::array<std::int64_t, 3>>& at) {
    std::filesystem::create_directories(folder);
    const Dims d = engine.volume().dims();
    for (std::size_t m = 0; m < engine.materials().size(); ++m) {
        const PaintedMaterial& mat = engine.materials()[m];
        if (!mat.weights) continue;
        for (int axis = 0; axis < 3; ++axis) {
            const std::int64_t index = at ? (*at)[std::size_t(axis)] : slice_to_show(mat, d, axis);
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

}  // namespace volpaint
