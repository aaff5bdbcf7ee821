#include "trainer/batch/convert_to_bdv.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>

#include "common/base/volume_error.h"
#include "common/volume/bdv_writer.h"
#include "common/volume/brick_grid.h"
#include "common/volume/open_source.h"
#include "common/volume/pyramid.h"
#include "common/volume/read_checks.h"
#include "common/volume/read_values.h"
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

// One pass over the values, brick by brick.
Encoding encoding_for(const VoxelSource& source) {
    bool integers = true;
    float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
    const BrickGrid grid(source.layout().dims());
    std::vector<float> values;
    for (std::int64_t i = 0; i < grid.brick_count(); ++i) {
        const VoxelBox box = grid.box(grid.unlinear(i));
        values.resize(static_cast<std::size_t>(box.count()));
        read_values(source, 0, box, values);
        for (const float v : values) {
            if (!std::isfinite(v)) continue;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            integers = integers && v == std::round(v);
        }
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

void write_with_progress(const VoxelSource& source, const std::string& output) {
    std::printf("writing %s and %s\n", output.c_str(), bdv_hdf5_path(output).c_str());
    {
        ProgressStep step("BigDataViewer pyramid");
        write_bdv(source, output, [&step](double fraction) { step.update(fraction); });
    }
    const auto levels = pyramid_dims(source.layout().dims());
    std::printf("wrote %s: %s, %zu levels, the top %s\n", output.c_str(),
                to_string(source.layout().dims()).c_str(), levels.size(),
                to_string(levels.back()).c_str());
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

void convert_to_bdv(const std::string& input, const std::string& output, const LoadOptions& load) {
    const std::string out = output.empty() ? default_bdv_output(input) : output;
    if (!out.ends_with(".xml"))
        throw VolumeError(out, "a BigDataViewer output is an .xml (its .h5 goes beside it)");
    if (std::filesystem::absolute(out) == std::filesystem::absolute(input))
        throw VolumeError(out, "is the input itself");
    // Converting is how a file that cannot be read in pieces (a .nii.gz) is made one that can:
    // such a file is loaded whole whatever the memory budget (the memory limit still holds).
    LoadOptions whole = load;
    whole.memory_budget = std::numeric_limits<std::uint64_t>::max();
    const auto source = open_source(input, whole);
    if (bdv_holds(source->layout())) return write_with_progress(*source, out);
    if (source->layout().channels != 1)
        throw VolumeError(input, std::to_string(source->layout().channels) +
                                     " channels; BigDataViewer's HDF5 holds one channel");
    const Encoding encoding = encoding_for(*source);
    if (encoding.quantised)
        std::printf("%s holds non-integer values: quantised to 16 bits over %g..%g (step %g)\n",
                    input.c_str(), encoding.map.inter,
                    encoding.map.inter + 65535.0 * encoding.map.slope, encoding.map.slope);
    write_with_progress(EncodedSource(*source, encoding), out);
}

}  // namespace volpaint
