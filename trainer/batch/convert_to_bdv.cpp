#include "trainer/batch/convert_to_bdv.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>

#include "common/base/volume_error.h"
#include "common/volume/bdv_writer.h"
#include "common/volume/hdf5_source.h"
#include "common/volume/pyramid.h"
#include "trainer/batch/progress_reporter.h"

namespace volpaint {

namespace {

// How a loaded volume's float values become BigDataViewer's 16-bit voxels: exactly when they are
// integers that fit uint16 or int16 (every 8- and 16-bit file, scaled or not), else quantised
// over their range (value = stored * slope + inter, the ValueMap written beside the voxels).
struct Encoding {
    DataType type = DataType::UInt16;
    ValueMap map;
    bool quantised = false;
};

Encoding encoding_for(const Volume& volume) {
    bool integers = true;
    float lo = std::numeric_limits<float>::max(), hi = std::numeric_limits<float>::lowest();
    for (const float v : volume.data()) {
        if (!std::isfinite(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
        integers = integers && v == std::round(v);
    }
    if (lo > hi) lo = hi = 0;  // nothing finite
    if (integers && lo >= 0 && hi <= 65535) return {DataType::UInt16, {}, false};
    if (integers && lo >= -32768 && hi <= 32767) return {DataType::Int16, {}, false};
    const float slope = hi > lo ? (hi - lo) / 65535.0f : 1.0f;
    return {DataType::UInt16, {slope, lo}, true};
}

// A volume held in memory, read as its 16-bit encoding.
class EncodedVolume final : public VoxelSource {
  public:
    EncodedVolume(const Volume& volume, const Encoding& encoding, std::string name)
        : volume_(volume), encoding_(encoding), name_(std::move(name)) {
        layout_.type = encoding.type;
        layout_.spacing = volume.spacing();
        layout_.orientation = volume.orientation;
        layout_.map = encoding.map;
        layout_.levels = {SourceLevel{.dims = volume.dims()}};
    }
    const SourceLayout& layout() const override { return layout_; }
    std::string name() const override { return name_; }
    void read(int, const VoxelBox& box, std::span<std::byte> out) const override {
        std::size_t at = 0;
        for (std::int64_t z = box.lo[2]; z < box.hi[2]; ++z)
            for (std::int64_t y = box.lo[1]; y < box.hi[1]; ++y)
                for (std::int64_t x = box.lo[0]; x < box.hi[0]; ++x, at += 2) {
                    const std::uint16_t bits = encode(volume_.at(x, y, z));
                    std::memcpy(out.data() + at, &bits, 2);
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

    const Volume& volume_;
    Encoding encoding_;
    std::string name_;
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
    if (is_hdf5_path(input)) {
        write_with_progress(*open_hdf5_source(input, load.dataset, load), out);
        return;
    }
    const Volume volume = load_volume(input, load);
    const Encoding encoding = encoding_for(volume);
    if (encoding.quantised)
        std::printf("%s holds non-integer values: quantised to 16 bits over %g..%g (step %g)\n",
                    input.c_str(), encoding.map.inter,
                    encoding.map.inter + 65535.0 * encoding.map.slope, encoding.map.slope);
    write_with_progress(EncodedVolume(volume, encoding, input), out);
}

}  // namespace volpaint
