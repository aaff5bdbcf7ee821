#include "common/volume/voxel_codec.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <tuple>
#include <type_traits>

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

// Turns values of `type` between the file's byte order and the host's, in place.
void swap_in_place(DataType type, std::span<std::byte> bytes) {
    with_stored_type(type, true, [&](auto stored, bool swap) {
        using T = decltype(stored);
        if (!swap || sizeof(T) == 1) return;
        auto* p = reinterpret_cast<std::uint8_t*>(bytes.data());
        for (std::size_t i = 0; i + sizeof(T) <= bytes.size(); i += sizeof(T))
            store_value<T>(p + i, load_value<T>(p + i, true), false);
    });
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

KeptLayout kept_layout(DataType file_type, float slope, float inter) {
    const DataType kept = kept_type(file_type);
    if (kept == DataType::Float32 || kept == DataType::RGB24) return {kept, {}};
    const ValueMap map{slope, inter};
    return {kept, map.identity() ? ValueMap{} : map};
}

void append_kept(std::span<const std::uint8_t> bytes, DataType file_type, bool swapped, float slope,
                 float inter, std::vector<std::byte>& out) {
    const std::size_t before = out.size();
    const DataType kept = kept_type(file_type);
    if (kept == DataType::Float32) {
        const std::size_t count = bytes.size() / bytes_per_voxel(file_type);
        out.resize(before + count * sizeof(float));
        decode_voxels(bytes, file_type, swapped, slope, inter,
                      {reinterpret_cast<float*>(out.data() + before), count});
        return;
    }
    out.resize(before + bytes.size());
    std::memcpy(out.data() + before, bytes.data(), bytes.size());
    if (swapped) swap_in_place(kept, std::span(out).subspan(before));
}

Volume volume_of_bytes(Dims dims, int channels, Spacing spacing, DataType file_type, bool swapped,
                       std::vector<std::byte> bytes) {
    const DataType kept = kept_type(file_type);
    if (kept == file_type) {
        if (swapped) swap_in_place(kept, bytes);
        return Volume(dims, channels, spacing, kept, {}, std::move(bytes));
    }
    Volume volume(dims, channels, spacing);
    decode_voxels({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()}, file_type,
                  swapped, 0, 0, volume.floats());
    return volume;
}

Volume narrowed_to(Volume volume, DataType type) {
    if (type == DataType::Float32 || volume.stored_type() != DataType::Float32) return volume;
    Volume out(volume.dims(), volume.channels(), volume.spacing(), type);
    out.orientation = volume.orientation;
    out.source = volume.source;
    const std::span<const float> in = volume.floats();
    out.visit_stored([&](auto stored) {
        using T = typename decltype(stored)::value_type;
        for (std::size_t i = 0; i < in.size(); ++i) stored[i] = static_cast<T>(in[i]);
    });
    return out;
}

std::vector<std::uint8_t> encode_volume(const Volume& volume, DataType type, bool swapped) {
    const bool same = volume.stored_type() == type ||
                      (type == DataType::UInt8 && volume.stored_type() == DataType::RGB24);
    if (same && volume.value_map().identity()) {
        const auto bytes = volume.stored();
        std::vector<std::uint8_t> out(bytes.size());
        if (!bytes.empty()) std::memcpy(out.data(), bytes.data(), bytes.size());
        if (swapped) swap_in_place(type, std::as_writable_bytes(std::span(out)));
        return out;
    }
    if (volume.stored_type() == DataType::Float32)
        return encode_voxels(volume.floats(), type, swapped);
    std::vector<float> values(volume.value_count());
    volume.values(0, values);
    return encode_voxels(values, type, swapped);
}

namespace {

// A map that turns some stored integer into NaN or Inf: a non-finite slope or intercept, or one
// that overflows float at either end of the type.
bool map_gives_nonfinite(const Volume& volume) {
    if (volume.stored_type() == DataType::Float32) return false;
    const ValueMap& map = volume.value_map();
    if (map.identity()) return false;
    if (!std::isfinite(map.slope) || !std::isfinite(map.inter)) return true;
    return volume.visit_stored([&](auto stored) {
        using T = std::remove_const_t<typename decltype(stored)::value_type>;
        return !std::isfinite(map.value(std::numeric_limits<T>::lowest())) ||
               !std::isfinite(map.value(std::numeric_limits<T>::max()));
    });
}

}  // namespace

void apply_nonfinite_policy(Volume& volume, bool reject, const std::string& path) {
    if (map_gives_nonfinite(volume)) volume.widen_to_float();
    if (volume.stored_type() != DataType::Float32) {
        volume.source.nonfinite_count = 0;
        std::tie(volume.source.original_min, volume.source.original_max) = volume.value_range();
        return;
    }
    std::int64_t bad = 0;
    for (float v : volume.floats()) bad += !std::isfinite(v);
    volume.source.nonfinite_count = bad;
    const auto [lo, hi] = volume.value_range();
    if (bad > 0) {
        if (bad == static_cast<std::int64_t>(volume.floats().size()))
            throw VolumeError(path, "every voxel is NaN or Inf");
        if (reject)
            throw VolumeError(path, std::to_string(bad) + " NaN/Inf voxels (policy: reject)");
        for (float& v : volume.floats())
            if (!std::isfinite(v)) v = lo;
    }
    volume.source.original_min = lo;
    volume.source.original_max = hi;
}

}  // namespace volpaint
