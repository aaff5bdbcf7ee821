#pragma once
// A volume as every part of volpaint holds it: the voxels in the type the file stores them
// (uint8, int8, int16, uint16, float32, or rgb24 as three uint8 channels), x fastest, with the
// file's ValueMap (NIfTI's scl_slope / scl_inter) that turns a stored voxel into its value. Files
// stored as int32, uint32 or float64 are kept as float32 values (no narrower type holds them
// exactly), and so is a float32 file that the ValueMap scales or whose NaN/Inf voxels were
// replaced: a float32 volume's map is always the identity. Consumers read values through at(),
// values() or values_row(), all through ValueMap::value, so a uint16 volume and its float32 copy
// give the same values bit for bit.
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "common/volume/value_map.h"

namespace volpaint {

// The datatype a volume had on disk; kept so a writer or a SCENE message can report it.
enum class DataType { UInt8, Int8, Int16, UInt16, Int32, UInt32, Float32, Float64, RGB24 };

std::string to_string(DataType type);
DataType data_type_from_string(const std::string& name);  // throws std::invalid_argument
std::size_t bytes_per_voxel(DataType type);               // RGB24 -> 3
// The type a volume keeps for voxels a file stores as `file_type`: the file's own type where it is
// one a Volume holds, else Float32 (int32, uint32, float64).
DataType kept_type(DataType file_type);

struct Dims {
    std::int64_t x = 0, y = 0, z = 0;
    std::int64_t count() const { return x * y * z; }
    bool operator==(const Dims&) const = default;
};

// "181x217x181": how errors and logs name a grid.
std::string to_string(const Dims& dims);

struct Spacing {
    float x = 1, y = 1, z = 1;  // millimetres (or the file's unit) per voxel
    bool operator==(const Spacing&) const = default;
};

// Where a volume sits in the world, copied from its source so written results overlay it.
struct Orientation {
    std::int16_t qform_code = 0, sform_code = 0;
    float quatern_b = 0, quatern_c = 0, quatern_d = 0;
    float qoffset_x = 0, qoffset_y = 0, qoffset_z = 0;
    float qfac = 1;
    std::array<std::array<float, 4>, 3> srow{};  // sform rows
    std::int8_t xyzt_units = 2;                  // NIfTI code: millimetres
};

// What loading found beside the voxels themselves.
struct SourceInfo {
    std::string path;
    DataType datatype = DataType::Float32;
    float original_min = 0, original_max = 0;  // over finite voxels, after scaling
    std::int64_t nonfinite_count = 0;          // NaN or Inf voxels found (then replaced)
    // The file's own grey window (DICOM's WindowCenter / WindowWidth), in voxel values; a width
    // of 0: the file has none.
    float window_center = 0, window_width = 0;
};

// Where a volume that is a window of a larger grid sits in it: a box read from a source too big
// to hold whole (volume_window.h). Position inputs are computed in grid coordinates, so a
// window's voxels get the features, and so the probabilities, they have in the whole volume.
struct GridPlacement {
    std::array<std::int64_t, 3> origin{};
    Dims grid{};  // empty: the volume is its whole grid
};

class Volume {
  public:
    Volume() = default;
    // Float32 voxels, zero.
    Volume(Dims dims, int channels, Spacing spacing = {});
    // Voxels stored as `stored` (one a Volume keeps; RGB24 has 3 channels), zero; their value is
    // `map`.value(stored). Throws std::invalid_argument for a type a Volume does not keep.
    Volume(Dims dims, int channels, Spacing spacing, DataType stored, ValueMap map = {});
    // Takes float32 voxels already filled (e.g. as they arrived over the wire), without
    // zero-filling first; throws std::invalid_argument when their count does not match dims x
    // channels.
    Volume(Dims dims, int channels, Spacing spacing, std::vector<float> data);
    // Takes voxels already stored as `stored` (host byte order); throws std::invalid_argument
    // when their bytes do not match dims x channels.
    Volume(Dims dims, int channels, Spacing spacing, DataType stored, ValueMap map,
           std::vector<std::byte> bytes);

    const Dims& dims() const { return dims_; }
    int channels() const { return channels_; }
    const Spacing& spacing() const { return spacing_; }
    void set_spacing(Spacing s) { spacing_ = s; }

    // How the voxels are held: the type of one channel's value (RGB24: 3 uint8 channels), the
    // bytes of one such value, the map to values, and the bytes the voxels take in memory.
    DataType stored_type() const { return stored_type_; }
    std::size_t value_bytes() const { return value_bytes_; }
    const ValueMap& value_map() const { return map_; }
    std::size_t memory_bytes() const { return stored_.size(); }
    // dims x channels: how many values the volume holds.
    std::size_t value_count() const { return stored_.size() / value_bytes_; }

    // Interleaved: channel fastest, then x, y, z.
    std::size_t index(std::int64_t x, std::int64_t y, std::int64_t z) const {
        return static_cast<std::size_t>(((z * dims_.y + y) * dims_.x + x) * channels_);
    }
    float at(std::int64_t x, std::int64_t y, std::int64_t z, int c = 0) const {
        return value(index(x, y, z) + std::size_t(c));
    }
    // The value at flat index i (index() + channel).
    float value(std::size_t i) const {
        switch (stored_type_) {
            case DataType::UInt8:
            case DataType::RGB24:
                return map_.value(stored_as<std::uint8_t>()[i]);
            case DataType::Int8:
                return map_.value(stored_as<std::int8_t>()[i]);
            case DataType::Int16:
                return map_.value(stored_as<std::int16_t>()[i]);
            case DataType::UInt16:
                return map_.value(stored_as<std::uint16_t>()[i]);
            default:
                return stored_as<float>()[i];
        }
    }
    // The values at flat indices [first, first + out.size()), as at() gives them.
    void values(std::size_t first, std::span<float> out) const;
    // Row (y, z), all channels interleaved: dims().x * channels() values.
    void values_row(std::int64_t y, std::int64_t z, std::span<float> out) const {
        values(index(0, y, z), out);
    }

    // The float32 voxels themselves, for volumes stored as float32 (their map is the identity);
    // throws std::logic_error for any other stored type.
    std::span<float> floats();
    std::span<const float> floats() const;
    float& at(std::int64_t x, std::int64_t y, std::int64_t z, int c = 0) {
        return floats()[index(x, y, z) + std::size_t(c)];
    }

    // The stored voxels as bytes (host byte order), and as their C++ type T, which must be the
    // stored one (uint8_t for UInt8 and RGB24; not checked: visit_stored picks it).
    std::span<std::byte> stored() { return stored_; }
    std::span<const std::byte> stored() const { return stored_; }
    template <typename T>
    std::span<const T> stored_as() const {
        return {reinterpret_cast<const T*>(stored_.data()), stored_.size() / sizeof(T)};
    }
    template <typename T>
    std::span<T> stored_as() {
        return {reinterpret_cast<T*>(stored_.data()), stored_.size() / sizeof(T)};
    }
    // Calls f with stored_as<T>() for the stored T (uint8_t, int8_t, int16_t, uint16_t or float).
    template <typename F>
    decltype(auto) visit_stored(F&& f) const {
        return visit(*this, std::forward<F>(f));
    }
    template <typename F>
    decltype(auto) visit_stored(F&& f) {
        return visit(*this, std::forward<F>(f));
    }

    // Turns the volume into float32 holding its values (for a reader whose float32 file is
    // scaled, or a writer of edits); no-op for a float32 volume.
    void widen_to_float();

    // Min and max over all channels of the finite values held now.
    std::pair<float, float> value_range() const;

    SourceInfo source;
    Orientation orientation;
    GridPlacement placement;
    // The grid the volume's voxels sit in, and voxel i's index along `axis` in it.
    Dims grid_dims() const { return placement.grid.count() > 0 ? placement.grid : dims_; }
    std::int64_t grid_index(int axis, std::int64_t i) const { return placement.origin[axis] + i; }

  private:
    // The one switch over stored types, for a const and a mutable volume alike.
    template <typename Self, typename F>
    static decltype(auto) visit(Self& self, F&& f) {
        switch (self.stored_type_) {
            case DataType::UInt8:
            case DataType::RGB24:
                return f(self.template stored_as<std::uint8_t>());
            case DataType::Int8:
                return f(self.template stored_as<std::int8_t>());
            case DataType::Int16:
                return f(self.template stored_as<std::int16_t>());
            case DataType::UInt16:
                return f(self.template stored_as<std::uint16_t>());
            default:
                return f(self.template stored_as<float>());
        }
    }

    Dims dims_;
    int channels_ = 1;
    Spacing spacing_;
    DataType stored_type_ = DataType::Float32;
    std::size_t value_bytes_ = sizeof(float);
    ValueMap map_;
    std::vector<std::byte> stored_;
};

// One byte per voxel: 0 = nothing, else a material or paint label.
class LabelVolume {
  public:
    LabelVolume() = default;
    explicit LabelVolume(Dims dims, Spacing spacing = {});
    const Dims& dims() const { return dims_; }
    const Spacing& spacing() const { return spacing_; }
    std::size_t index(std::int64_t x, std::int64_t y, std::int64_t z) const {
        return static_cast<std::size_t>((z * dims_.y + y) * dims_.x + x);
    }
    std::uint8_t at(std::int64_t x, std::int64_t y, std::int64_t z) const {
        return data_[index(x, y, z)];
    }
    std::uint8_t& at(std::int64_t x, std::int64_t y, std::int64_t z) {
        return data_[index(x, y, z)];
    }
    std::vector<std::uint8_t>& data() { return data_; }
    const std::vector<std::uint8_t>& data() const { return data_; }
    std::int64_t count_nonzero() const;

    Orientation orientation;

  private:
    Dims dims_;
    Spacing spacing_;
    std::vector<std::uint8_t> data_;
};

// A label volume from a volume: voxel > threshold (first channel).
LabelVolume threshold_mask(const Volume& volume, float threshold);

}  // namespace volpaint
