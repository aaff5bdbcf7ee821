#include "common/volume/voxel_codec.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "common/base/byte_order.h"
#include "common/base/volume_error.h"
#include "common/volume/value_map.h"

namespace volpaint {

namespace {

template <typename T>
void decode_as(std::span<const std::uint8_t> bytes, bool swapped, float slope, float inter,
               std::span<float> out) {
    const std::uint8_t* p = bytes.data();
    const ValueMap map{slope, inter};
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = map.value(load_value<T>(p + i * sizeof(T), swapped));
}

template <typename T>
void widen_as(std::span<float> values) {
    const auto* bytes = reinterpret_cast<const unsigned char*>(values.data());
    for (std::size_t i = values.size(); i-- > 0;) {
        T v;
        std::memcpy(&v, bytes + i * sizeof(T), sizeof(T));
        values[i] = static_cast<float>(v);
    }
}

template <typename T>
void encode_as(std::span<const float> values, bool swapped, std::vector<std::uint8_t>& out) {
    out.resize(values.size() * sizeof(T));
    for (std::size_t i = 0; i < values.size(); ++i) {
        T v;
        if constexpr (std::is_floating_point_v<T>) {
            v = static_cast<T>(values[i]);
        } else {
            const double lo = static_cast<double>(std::numeric_limits<T>::lowest());
            const double hi = static_cast<double>(std::numeric_limits<T>::max());
            const double x =
                std::isnan(values[i]) ? 0.0 : std::round(static_cast<double>(values[i]));
            v = static_cast<T>(std::clamp(x, lo, hi));
        }
        store_value<T>(out.data() + i * sizeof(T), v, swapped);
    }
}

// Calls f with a value of the C++ type that stores one component of `type`, and whether the
// file's byte order applies (never to RGB24's single bytes).
template <typename F>
void with_stored_type(DataType type, bool swapped, F f) {
    switch (type) {
        case DataType::UInt8:
            return f(std::uint8_t{}, swapped);
        case DataType::Int8:
            return f(std::int8_t{}, swapped);
        case DataType::Int16:
            return f(std::int16_t{}, swapped);
        case DataType::UInt16:
            return f(std::uint16_t{}, swapped);
        case DataType::Int32:
            return f(std::int32_t{}, swapped);
        case DataType::UInt32:
            return f(std::uint32_t{}, swapped);
        case DataType::Float32:
            return f(float{}, swapped);
        case DataType::Float64:
            return f(double{}, swapped);
        case DataType::RGB24:
            return f(std::uint8_t{}, false);
    }
}

}  // namespace

void decode_voxels(std::span<const std::uint8_t> bytes, DataType type, bool swapped, float slope,
                   float inter, std::span<float> out) {
    // NIfTI never scales RGB24.
    if (type == DataType::RGB24) slope = inter = 0.0f;
    with_stored_type(type, swapped, [&](auto stored, bool swap) {
        decode_as<decltype(stored)>(bytes, swap, slope, inter, out);
    });
}

void widen_in_place(DataType type, std::span<float> values) {
    with_stored_type(type, false, [&](auto stored, bool) {
        using T = decltype(stored);
        if constexpr (sizeof(T) > sizeof(float))
            throw std::invalid_argument("widen_in_place: " + to_string(type) +
                                        " is wider than float");
        else if constexpr (!std::is_same_v<T, float>)
            widen_as<T>(values);
    });
}

std::vector<std::uint8_t> encode_voxels(std::span<const float> values, DataType type,
                                        bool swapped) {
    std::vector<std::uint8_t> out;
    with_stored_type(type, swapped, [&](auto stored, bool swap) {
        encode_as<decltype(stored)>(values, swap, out);
    });
    return out;
}

void apply_nonfinite_policy(Volume& volume, bool reject, const std::string& path) {
    std::int64_t bad = 0;
    for (float v : volume.data()) bad += !std::isfinite(v);
    volume.source.nonfinite_count = bad;
    const auto [lo, hi] = volume.value_range();
    if (bad > 0) {
        if (bad == static_cast<std::int64_t>(volume.data().size()))
            throw VolumeError(path, "every voxel is NaN or Inf");
        if (reject)
            throw VolumeError(path, std::to_string(bad) + " NaN/Inf voxels (policy: reject)");
        for (float& v : volume.data())
            if (!std::isfinite(v)) v = lo;
    }
    volume.source.original_min = lo;
    volume.source.original_max = hi;
}

}  // namespace volpaint
