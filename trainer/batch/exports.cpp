#include "trainer/batch/exports.h"

#include <cstdio>
#include <filesystem>

#include "common/base/plane_slabs.h"
#include "common/base/png_writer.h"
#include "common/classify/classify.h"
#include "common/classify/slice_geometry.h"
#include "common/mesh/surface_mesh.h"
#include "common/session/weight_set_io.h"
#include "common/volume/volume_io.h"
#include "trainer/batch/export_files.h"
#include "trainer/batch/label_tables.h"
#include "trainer/engine/engine.h"
#include "trainer/engine/slice_image.h"
#include "trainer/engine/slice_plane.h"

namespace volpaint {

namespace {

// Classification is about a third of a compressed export's time; the writing the rest.
constexpr double kClassifyShare = 0.35;

// Classified a slab of planes at a time as the file is written: a 512^3 export never holds the
// probabilities whole, nor zeroes and faults in 512 MiB for them.
FloatPlanes probability_planes(const ExportSource& source, std::size_t m, PlaneWindows& windows) {
    return {export_dims(source), export_spacing(source), export_orientation(source),
            [&source, &windows, m](std::int64_t first, std::int64_t last, std::span<float> out) {
                classify_export_planes(source, windows.covering(first, last),
                                       *source.materials[m].weights, first, last, out);
            }};
}

// Reports a file's classification as its first part and its writing as the rest.
struct FileProgress {
    const ExportProgress& progress;
    std::string file;
    ClassifyProgress classifying(double from, double to) const {
        if (!progress) return {};
        return [this, from, to](double f) { progress(file, from + (to - from) * f); };
    }
    std::function<void(double)> writing() const {
        if (!progress) return {};
        return [this](double f) { progress(file, kClassifyShare + (1 - kClassifyShare) * f); };
    }
};

// The slice each axis was painted on first, or the middle one.
std::int64_t slice_to_show(const PaintedMaterial& m, const Dims& d, int axis) {
    for (const Stroke& s : m.strokes())
        if (s.axis == axis) return s.center[axis];
    const std::int64_t n[3] = {d.x, d.y, d.z};
    return n[axis] / 2;
}

}  // namespace

void export_probabilities(const ExportSource& source, const std::string& path,
                          const ExportProgress& progress) {
    const auto& ms = source.materials;
    for (std::size_t m = 0; m < ms.size(); ++m) {
        if (!ms[m].weights) continue;
        const FileProgress file{progress, material_file(path, m, ms[m].style.name)};
        if (progress) progress(file.file, 0.0);
        PlaneWindows windows(source);
        write_nifti(file.file, probability_planes(source, m, windows), [&](double f) {
            if (progress) progress(file.file, f);
        });
        std::printf("wrote %s (probability of %s)\n", file.file.c_str(), ms[m].style.name.c_str());
    }
}

namespace {

// Labels slab by slab: each material's probability over a slab of planes, every voxel at
// p >= 0.5 taking that material's label over any earlier one's (kLabelOrderRule), so no
// full-size probability (512 MiB at 512^3 per material) is ever made.
template <typename Label>
void label_planes(const ExportSource& source, PlaneWindows& windows, std::int64_t first,
                  std::int64_t last, std::span<Label> labels, std::vector<float>& p) {
    std::fill(labels.begin(), labels.end(), Label{0});
    p.resize(labels.size());
    const ExportPlanes& planes = windows.covering(first, last);
    for (std::size_t m = 0; m < source.materials.size(); ++m) {
        if (!source.materials[m].weights) continue;
        classify_export_planes(source, planes, *source.materials[m].weights, first, last, p);
        for (std::size_t i = 0; i < p.size(); ++i)
            if (p[i] >= 0.5f) labels[i] = static_cast<Label>(m + 1);
    }
}

// A source too big to hold: its labels are classified and written a slab at a time, never held.
void write_streamed_labels(const ExportSource& source, const std::string& path,
                           const FileProgress& file) {
    std::vector<float> p;
    PlaneWindows windows(source);
    FloatPlanes planes{export_dims(source), export_spacing(source), export_orientation(source),
                       [&](std::int64_t first, std::int64_t last, std::span<float> out) {
                           label_planes(source, windows, first, last, out, p);
                       }};
    planes.datatype = DataType::UInt8;
    planes.labels = true;
    write_nifti(path, planes, file.writing());
}

}  // namespace

void export_labels(const ExportSource& source, const std::string& path,
                   const ExportProgress& progress) {
    const FileProgress file{progress, path};
    if (progress) progress(path, 0.0);
    std::vector<LabelEntry> entries;
    for (std::size_t m = 0; m < source.materials.size(); ++m)
        if (source.materials[m].weights) {
            const MaterialStyle& style = source.materials[m].style;
            entries.push_back({.value = int(m + 1), .name = style.name, .colour = style.colour});
        }
    if (!source.volume) {
        write_streamed_labels(source, path, file);
        const auto tables = write_label_tables(path, entries);
        std::printf("wrote %s (labels: 0 none, k = material k; names and colours in %s, %s)\n",
                    path.c_str(), tables[0].c_str(), tables[1].c_str());
        return;
    }
    const Volume& volume = *source.volume;
    LabelVolume labels(volume.dims(), volume.spacing());
    labels.orientation = volume.orientation;
    const Dims d = volume.dims();
    const std::int64_t plane = d.x * d.y;
    std::vector<float> p;  // a slab's, reused
    PlaneWindows windows(source);
    const auto report = file.classifying(0, kClassifyShare);
    for_each_plane_slab(d.z, planes_within(4 << 20, plane, sizeof(float)),
                        [&](std::int64_t first, std::int64_t last) {
                            const auto out = std::span(labels.data())
                                                 .subspan(std::size_t(first * plane),
                                                          std::size_t((last - first) * plane));
                            label_planes(source, windows, first, last, out, p);
                            if (report) report(double(last) / double(d.z));
                        });
    write_nifti(path, labels, file.writing());
    const auto tables = write_label_tables(path, entries);
    std::printf("wrote %s (labels: 0 none, k = material k; names and colours in %s, %s)\n",
                path.c_str(), tables[0].c_str(), tables[1].c_str());
}

void export_meshes(const ExportSource& source, const std::string& path,
                   const ExportProgress& progress) {
    const auto& ms = source.materials;
    if (!source.volume)
        throw std::invalid_argument(path +
                                    ": a surface mesh needs the whole probability volume, "
                                    "which a volume larger than memory does not fit");
    const Volume& v = *source.volume;
    for (std::size_t m = 0; m < ms.size(); ++m) {
        if (!ms[m].weights) continue;
        const FileProgress file{progress, material_file(path, m, ms[m].style.name)};
        const std::string& out = file.file;
        const OpacityRamp& ramp = ms[m].style.ramp;
        auto p = classify_material(source, m, file.classifying(0, 0.5));
        const MeshSummary s =
            write_surface_mesh(out, p, v.dims(), voxel_to_world(v.orientation, v.spacing()),
                               {.threshold = 0.5f * (ramp.lo + ramp.hi)});
        std::printf("wrote %s (surface of %s at p = %.2f: %lld triangles)\n", out.c_str(),
                    ms[m].style.name.c_str(), 0.5 * (ramp.lo + ramp.hi),
                    static_cast<long long>(s.triangles));
        if (progress) progress(out, 1.0);
    }
}

void export_weights(const ExportSource& source, const std::string& path) {
    std::vector<WeightSet> sets;
    std::vector<MaterialStyle> styles;
    for (const ExportMaterial& m : source.materials) {
        if (!m.weights) continue;
        sets.push_back(*m.weights);
        styles.push_back(m.style);
    }
    save_weights_json(path, sets, source.spec, styles);
    std::printf("wrote %s (weights of %zu materials)\n", path.c_str(), sets.size());
}

std::vector<NamedImage> slice_images(const Engine& engine,
                                     const std::optional<std::array<std::int64_t, 3>>& at) {
    std::vector<NamedImage> images;
    const Dims d = engine.dims();
    for (std::size_t m = 0; m < engine.materials().size(); ++m) {
        const PaintedMaterial& mat = engine.materials()[m];
        if (!mat.weights) continue;
        for (int axis = 0; axis < 3; ++axis) {
            const std::int64_t index = at ? (*at)[std::size_t(axis)] : slice_to_show(mat, d, axis);
            const auto [w, h] = slice_size(d, axis);
            std::vector<float> p(static_cast<std::size_t>(w * h));
            engine.classify_slice(m, axis, index, p);
            RgbImage grey =
                grey_plane(full_plane(engine.voxels(), axis, index, 0), engine.display_range());
            tint_with_paint(grey, mat.paint, axis, index, mat.style.colour, 0.6f);
            images.push_back(
                {slice_image_name(mat.style.name, axis, index),
                 side_by_side({grey, with_colour_bar(probability_slice(p, d, axis))})});
        }
    }
    return images;
}

void write_slice_images(const std::string& folder, const std::vector<NamedImage>& images) {
    std::filesystem::create_directories(folder);
    for (const NamedImage& n : images) {
        const std::string path = folder + "/" + n.name;
        write_png_rgb(path, n.image.width, n.image.height, n.image.rgb);
        std::printf("wrote %s\n", path.c_str());
    }
}

void export_slices(const Engine& engine, const std::string& folder,
                   const std::optional<std::array<std::int64_t, 3>>& at) {
    write_slice_images(folder, slice_images(engine, at));
}

}  // namespace volpaint
