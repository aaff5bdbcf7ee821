#include "common/volume/volume.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>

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

DataType kept_type(DataType file_type) {
    switch (file_type) {
        case DataType::Int32:
        case DataType::UInt32:
        case DataType::Float64:
            return DataType::Float32;
        default:
            return file_type;
    }
}

Volume::Volume(Dims dims, int channels, Spacing spacing)
    : Volume(dims, channels, spacing, DataType::Float32) {}

Volume::Volume(Dims dims, int channels, Spacing spacing, DataType stored, ValueMap map)
    : dims_(dims), channels_(channels), spacing_(spacing), stored_type_(stored), map_(map) {
    if (kept_type(stored) != stored)
        throw std::invalid_argument("volume: voxels stored as " + to_string(stored) +
                                    " are kept as float32");
    if (stored == DataType::RGB24 && channels != 3)
        throw std::invalid_argument("volume: rgb24 voxels have 3 channels");
    // A float32 volume holds its values; RGB24 is never scaled (NIfTI's rule).
    if (stored == DataType::Float32 || stored == DataType::RGB24 || map_.identity()) map_ = {};
    value_bytes_ = stored == DataType::RGB24 ? 1 : bytes_per_voxel(stored);
    stored_.resize(static_cast<std::size_t>(dims.count()) * std::size_t(channels) * value_bytes_);
}

Volume::Volume(Dims dims, int channels, Spacing spacing, std::vector<float> data)
    : dims_(dims), channels_(channels), spacing_(spacing) {
    if (data.size() != static_cast<std::size_t>(dims.count()) * std::size_t(channels))
        throw std::invalid_argument("volume: " + std::to_string(data.size()) +
                                    " voxels given for dims of " +
                                    std::to_string(dims.count() * channels));
    stored_.resize(data.size() * sizeof(float));
    if (!data.empty()) std::memcpy(stored_.data(), data.data(), stored_.size());
}

Volume::Volume(Dims dims, int channels, Spacing spacing, DataType stored, ValueMap map,
               std::vector<std::byte> bytes)
    : Volume(Dims{}, channels, spacing, stored, map) {
    dims_ = dims;
    if (bytes.size() !=
        static_cast<std::size_t>(dims.count()) * std::size_t(channels) * value_bytes_)
        throw std::invalid_argument(
            "volume: " + std::to_string(bytes.size()) + " bytes given for dims of " +
            std::to_string(dims.count() * channels) + " " + to_string(stored) + " values");
    stored_ = std::move(bytes);
}

void Volume::values(std::size_t first, std::span<float> out) const {
    const ValueMap map = map_;
    visit_stored([&](auto stored) {
        const auto in = stored.subspan(first, out.size());
        if constexpr (std::is_same_v<typename decltype(in)::value_type, const float>) {
            std::copy(in.begin(), in.end(), out.begin());
        } else if (map.identity()) {
            for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<float>(in[i]);
        } else {
            for (std::size_t i = 0; i < out.size(); ++i) out[i] = map.value(in[i]);
        }
    });
}

std::span<float> Volume::floats() {
    if (stored_type_ != DataType::Float32)
        throw std::logic_error("volume: float access to voxels stored as " +
                               to_string(stored_type_));
    return stored_as<float>();
}

std::span<const float> Volume::floats() const {
    if (stored_type_ != DataType::Float32)
        throw std::logic_error("volume: float access to voxels stored as " +
                               to_string(stored_type_));
    return stored_as<float>();
}

void Volume::widen_to_float() {
    if (stored_type_ == DataType::Float32) return;
    std::vector<float> all(value_count());
    values(0, all);
    stored_.resize(all.size() * sizeof(float));
    if (!all.empty()) std::memcpy(stored_.data(), all.data(), stored_.size());
    stored_type_ = DataType::Float32;
    value_bytes_ = sizeof(float);
    map_ = {};
}

std::pair<float, float> Volume::value_range() const {
    return visit_stored([&](auto stored) -> std::pair<float, float> {
        using T = std::remove_const_t<typename decltype(stored)::value_type>;
        if constexpr (std::is_same_v<T, float>) {
            float lo = std::numeric_limits<float>::infinity();
            float hi = -lo;
            // Selects rather than a branch and fmin: the loop vectorises (a 512^3 volume: 1.7 s
            // -> ms).
            for (float v : stored) {
                const bool finite = std::fabs(v) <= std::numeric_limits<float>::max();
                lo = finite && v < lo ? v : lo;
                hi = finite && v > hi ? v : hi;
            }
            if (lo > hi) return {0.0f, 0.0f};
            return {lo, hi};
        } else {
            if (stored.empty()) return {0.0f, 0.0f};
            T lo = std::numeric_limits<T>::max(), hi = std::numeric_limits<T>::lowest();
            for (T v : stored) {
                lo = v < lo ? v : lo;
                hi = v > hi ? v : hi;
            }
            // The map is monotonic: decreasing where the slope is negative.
            const float a = map_.value(lo), b = map_.value(hi);
            return {std::min(a, b), std::max(a, b)};
        }
    });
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
    const auto c = static_cast<std::size_t>(volume.channels());
    for (std::size_t i = 0; i < mask.data().size(); ++i)
        mask.data()[i] = volume.value(i * c) > threshold;
    return mask;
}

}  // namespace volpaint
