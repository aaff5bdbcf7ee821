#include "common/volume/volume.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace volpaint {

namespace {
struct TypeName {
    DataType type;
    const char* name;
    std::size_t bytes;
};
constexpr TypeName kTypes[] = {
    {DataType::UInt8, "uint8", 1},     {DataType::Int8, "int8", 1},
    {DataType::Int16, "int16", 2},     {DataType::UInt16, "uint16", 2},
    {DataType::Int32, "int32", 4},     {DataType::UInt32, "uint32", 4},
    {DataType::Float32, "float32", 4}, {DataType::Float64, "float64", 8},
    {DataType::RGB24, "rgb24", 3},
};
}  // namespace

std::string to_string(const Dims& d) {
    return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
}

std::string to_string(DataType type) {
    for (const auto& t : kTypes)
        if (t.type == type) return t.name;
    return "unknown";
}

DataType data_type_from_string(const std::string& name) {
    for (const auto& t : kTypes)
        if (name == t.name) return t.type;
    throw std::invalid_argument("unknown datatype '" + name + "'");
}

std::size_t bytes_per_voxel(DataType type) {
    for (const auto& t : kTypes)
        if (t.type == type) return t.bytes;
    return 0;
}

Volume::Volume(Dims dims, int channels, Spacing spacing)
    : dims_(dims),
      channels_(channels),
      spacing_(spacing),
      data_(static_cast<std::size_t>(dims.count()) * channels, 0.0f) {}

Volume::Volume(Dims dims, int channels, Spacing spacing, std::vector<float> data)
    : dims_(dims), channels_(channels), spacing_(spacing), data_(std::move(data)) {
    if (data_.size() != static_cast<std::size_t>(dims.count()) * std::size_t(channels))
        throw std::invalid_argument("volume: " + std::to_string(data_.size()) +
                                    " voxels given for dims of " +
                                    std::to_string(dims.count() * channels));
}

std::pair<float, float> Volume::value_range() const {
    float lo = std::numeric_limits<float>::infinity();
    float hi = -lo;
    // Selects rather than a branch and fmin: the loop vectorises (a 512^3 volume: 1.7 s -> ms).
    for (float v : data_) {
        const bool finite = std::fabs(v) <= std::numeric_limits<float>::max();
        lo = finite && v < lo ? v : lo;
        hi = finite && v > hi ? v : hi;
    }
    if (lo > hi) return {0.0f, 0.0f};
    return {lo, hi};
}

LabelVolume::LabelVolume(Dims dims, Spacing spacing)
    : dims_(dims), spacing_(spacing), data_(static_cast<std::size_t>(dims.count()), 0) {}

std::int64_t LabelVolume::count_nonzero() const {
    std::int64_t n = 0;
    for (auto v : data_) n += v != 0;
    return n;
}

LabelVolume threshold_mask(const Volume& volume, float threshold) {
    LabelVolume mask(volume.dims(), volume.spacing());
    mask.orientation = volume.orientation;
    const auto& src = volume.data();
    const int c = volume.channels();
    for (std::size_t i = 0; i < mask.data().size(); ++i) mask.data()[i] = src[i * c] > threshold;
    return mask;
}

}  // namespace volpaint
