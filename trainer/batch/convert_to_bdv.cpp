#include "trainer/batch/convert_to_bdv.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>

#include "common/base/volume_error.h"
#include "common/volume/bdv_writer.h"
#include "common/volume/brick_grid.h"
#include "common/volume/memory_budget.h"
#include "common/volume/open_source.h"
#include "common/volume/pyramid.h"
#include "common/volume/read_checks.h"
#include "common/volume/read_values.h"
#include "common/volume/streamed_nifti_source.h"
#include "common/volume/voxel_file_layout.h"
#include "trainer/batch/progress_reporter.h"

namespace volpaint {

namespace {

// The stored types BigDataViewer's 16-bit voxels hold exactly (bdv_writer.h).
bool bdv_holds(const SourceLayout& layout) {
    const DataType t = layout.type;
    return layout.channels == 1 && (t == DataType::UInt8 || t == DataType::Int8 ||
                                    t == DataType::UInt16 || t == DataType::Int16);
}

// How other values (float32 stored, or a volume loaded whole as floats) become 16-bit voxels:
// exactly when they are integers that fit uint16 or int16 (every 8- and 16-bit file, scaled or
// not), else quantised over their range (value = stored * slope + inter, the ValueMap written
// beside the voxels).
struct Encoding {
    DataType type = DataType::UInt16;
    ValueMap map;
    bool quantised = false;
};

// One pass over the values, chunk by chunk in the order the write reads them (a streamed
// source is then inflated once for it).
Encoding encoding_for(const VoxelSource& source, const BdvWriteOptions& options,
                      const std::function<void(double)>& progress) {
    bool integers = true;
    float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
    const Dims& dims = source.layout().dims();
    const std::int64_t chunks = BrickGrid(dims, options.chunk).brick_count();
    std::vector<float> values;
    for (std::int64_t i = 0; i < chunks; ++i) {
        const VoxelBox box = bdv_chunk_box(dims, i, options);
        values.resize(static_cast<std::size_t>(box.count()));
        read_values(source, 0, box, values);
        for (const float v : values) {
            if (!std::isfinite(v)) continue;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            integers = integers && v == std::round(v);
        }
        progress(static_cast<double>(i + 1) / static_cast<double>(chunks));
    }
    if (lo > hi) lo = hi = 0;  // nothing finite
    if (integers && lo >= 0 && hi <= 65535) return {DataType::UInt16, {}, false};
    if (integers && lo >= -32768 && hi <= 32767) return {DataType::Int16, {}, false};
    const float slope = hi > lo ? (hi - lo) / 65535.0f : 1.0f;
    return {DataType::UInt16, {slope, lo}, true};
}

// A one-channel source read as its 16-bit encoding.
class EncodedSource final : public VoxelSource {
  public:
    EncodedSource(const VoxelSource& source, const Encoding& encoding)
        : source_(source), encoding_(encoding) {
        layout_.type = encoding.type;
        layout_.spacing = source.layout().spacing;
        layout_.orientation = source.layout().orientation;
        layout_.map = encoding.map;
        layout_.levels = {SourceLevel{.dims = source.layout().dims()}};
    }
    const SourceLayout& layout() const override { return layout_; }
    std::string name() const override { return source_.name(); }
    void read(int level, const VoxelBox& box, std::span<std::byte> out) const override {
        check_read(layout_, level, box, out.size(), name());
        std::vector<float> values(static_cast<std::size_t>(box.count()));
        read_values(source_, 0, box, values);
        for (std::size_t i = 0; i < values.size(); ++i) {
            const std::uint16_t bits = encode(values[i]);
            std::memcpy(out.data() + i * 2, &bits, 2);
        }
    }

  private:
    std::uint16_t encode(float v) const {
        if (!std::isfinite(v)) v = encoding_.quantised ? encoding_.map.inter : 0.0f;
        if (encoding_.quantised) {
            const double q = std::round((v - encoding_.map.inter) / encoding_.map.slope);
            return static_cast<std::uint16_t>(std::clamp(q, 0.0, 65535.0));
        }
        if (encoding_.type == DataType::Int16)
            return static_cast<std::uint16_t>(static_cast<std::int16_t>(v));
        return static_cast<std::uint16_t>(v);
    }

    const VoxelSource& source_;
    Encoding encoding_;
    SourceLayout layout_;
};

bool is_gzip_nifti(const std::string& path) {
    return path.ends_with(".nii.gz") || path.ends_with(".img.gz") || path.ends_with(".hdr.gz");
}

struct OpenedInput {
    std::unique_ptr<VoxelSource> source;
    BdvWriteOptions options;
    bool streamed = false;
    std::vector<std::string> notes;
};

// A .nii.gz over the memory budget is inflated front to back, the write following its planes
// (one slab of kBrickEdge file planes held); every other input is opened as everywhere else, under
// the budget (a file larger than it is then read with pread, not mapped: its mapped pages would
// count as this process's memory).
OpenedInput open_input(const std::string& input, const LoadOptions& load) {
    OpenedInput opened;
    if (is_gzip_nifti(input)) {
        if (const auto file = gzip_nifti_voxel_file(input)) {
            const std::uint64_t stored = static_cast<std::uint64_t>(file->dims.count()) *
                                         std::uint64_t(file->channels) * element_bytes(file->type);
            if (stored > memory_budget_of(load)) {
                auto streamed = std::make_unique<StreamedNiftiSource>(input, load.keep_file_axes);
                opened.options.slab_axis = streamed->plane_axis();
                opened.options.slab_descending = streamed->planes_descending();
                opened.source = std::move(streamed);
                opened.streamed = true;
                // The least a stream read front to back into 64^3 chunks can hold: a slab of
                // kBrickEdge whole planes. Under a budget below that, the slab is held anyway.
                const std::uint64_t slab =
                    stored / std::uint64_t(file->dims.z) *
                    std::uint64_t(std::min<std::int64_t>(kBrickEdge, file->dims.z));
                if (slab > memory_budget_of(load))
                    opened.notes.push_back("a slab of " + std::to_string(kBrickEdge) +
                                           " planes of " + input + " takes " +
                                           std::to_string(slab >> 20) +
                                           " MiB, more than the memory budget of " +
                                           std::to_string(memory_budget_of(load) >> 20) +
                                           " MiB: it is held nonetheless");
                return opened;
            }
        }
    }
    LoadOptions options = load;
    // A .nii.gz that cannot be streamed (a stored type the sources do not present) is loaded
    // whole whatever the budget: converting is how such a file becomes one read in pieces.
    if (is_gzip_nifti(input)) options.memory_budget = std::numeric_limits<std::uint64_t>::max();
    opened.source = open_source(input, options);
    return opened;
}

std::string summary_of(const std::string& output, const SourceLayout& layout) {
    const auto levels = pyramid_dims(layout.dims());
    return "wrote " + output + ": " + to_string(layout.dims()) + ", " +
           std::to_string(levels.size()) + " levels, the top " + to_string(levels.back());
}

}  // namespace

std::string default_bdv_output(const std::string& input) {
    std::filesystem::path path(input);
    while (path.has_extension()) {
        const std::string ext = path.extension().string();
        if (ext != ".gz" && ext != ".nii" && ext != ".h5" && ext != ".hdf5" && ext != ".hdf" &&
            ext != ".nrrd" && ext != ".mha" && ext != ".mhd" && ext != ".tif" && ext != ".tiff" &&
            ext != ".xml" && ext != ".json" && ext != ".hdr" && ext != ".img")
            break;
        path.replace_extension();
    }
    return path.string() + (input.ends_with(".xml") ? "-bdv.xml" : ".xml");
}

BdvConversion convert_to_bdv(const std::string& input, const std::string& output,
                             const LoadOptions& load, const ConvertProgress& progress,
                             const std::atomic<bool>* stop) {
    BdvConversion result;
    result.output = output.empty() ? default_bdv_output(input) : output;
    const std::string& out = result.output;
    if (!out.ends_with(".xml"))
        throw VolumeError(out, "a BigDataViewer output is an .xml (its .h5 goes beside it)");
    if (std::filesystem::absolute(out) == std::filesystem::absolute(input))
        throw VolumeError(out, "is the input itself");
    const auto report = [&](const std::string& step) {
        return [&, step](double fraction) {
            if (stop && stop->load()) throw ConversionStopped();
            if (progress) progress(step, fraction);
        };
    };
    OpenedInput opened = open_input(input, load);
    result.streamed = opened.streamed;
    result.notes = opened.notes;
    const VoxelSource& source = *opened.source;
    if (!bdv_holds(source.layout()) && source.layout().channels != 1)
        throw VolumeError(input, std::to_string(source.layout().channels) +
                                     " channels; BigDataViewer's HDF5 holds one channel");
    std::optional<EncodedSource> encoded;
    if (!bdv_holds(source.layout())) {
        const Encoding encoding =
            encoding_for(source, opened.options, report("finding the range of values"));
        if (encoding.quantised) {
            char note[256];
            std::snprintf(note, sizeof note,
                          "%s holds non-integer values: quantised to 16 bits over %g..%g (step %g)",
                          input.c_str(), encoding.map.inter,
                          encoding.map.inter + 65535.0 * encoding.map.slope, encoding.map.slope);
            result.notes.emplace_back(note);
        }
        encoded.emplace(source, encoding);
    }
    const VoxelSource& written = encoded ? static_cast<const VoxelSource&>(*encoded) : source;
    write_bdv(written, out, report("BigDataViewer pyramid"), opened.options);
    result.summary = summary_of(out, written.layout());
    return result;
}

void convert_to_bdv(const std::string& input, const std::string& output, const LoadOptions& load) {
    const std::string out = output.empty() ? default_bdv_output(input) : output;
    std::printf("writing %s and %s\n", out.c_str(), bdv_hdf5_path(out).c_str());
    std::optional<ProgressStep> step;
    std::string step_name;
    const BdvConversion result =
        convert_to_bdv(input, out, load, [&](const std::string& name, double fraction) {
            if (name != step_name) {
                step.reset();
                step.emplace(name);
                step_name = name;
            }
            step->update(fraction);
        });
    step.reset();
    if (result.streamed)
        std::printf("%s was inflated front to back, a slab of planes at a time\n", input.c_str());
    for (const auto& note : result.notes) std::printf("%s\n", note.c_str());
    std::printf("%s\n", result.summary.c_str());
}

}  // namespace volpaint
