#pragma once
// A volume as every part of volpaint sees it: float32 voxels (after NIfTI scaling), x fastest.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace volpaint {

// The datatype a volume had on disk; kept so a writer or a SCENE message can report it.
enum class DataType { UInt8, Int8, Int16, UInt16, Int32, UInt32, Float32, Float64, RGB24 };

std::string to_string(DataType type);
DataType data_type_from_string(const std::string& name);  // throws std::invalid_argument
std::size_t bytes_per_voxel(DataType type);               // RGB24 -> 3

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

class Volume {
  public:
    Volume() = default;
    Volume(Dims dims, int channels, Spacing spacing = {});
    // Takes voxels already filled (e.g. as they arrived over the wire), without zero-filling
    // first; throws std::invalid_argument when their count does not match dims x channels.
    Volume(Dims dims, int channels, Spacing spacing, std::vector<float> data);

    const Dims& dims() const { return dims_; }
    int channels() const { return channels_; }
    const Spacing& spacing() const { return spacing_; }
    void set_spacing(Spacing s) { spacing_ = s; }

    // Interleaved: channel fastest, then x, y, z.
    std::size_t index(std::int64_t x, std::int64_t y, std::int64_t z) const {
        return static_cast<std::size_t>(((z * dims_.y + y) * dims_.x + x) * channels_);
    }
    float at(std::int64_t x, std::int64_t y, std::int64_t z, int c = 0) const {
        return data_[index(x, y, z) + c];
    }
    float& at(std::int64_t x, std::int64_t y, std::int64_t z, int c = 0) {
        return data_[index(x, y, z) + c];
    }
    std::vector<float>& data() { return data_; }
    const std::vector<float>& data() const { return data_; }

    // Min and max over all channels of the finite values held now.
    std::pair<float, float> value_range() const;

    SourceInfo source;
    Orientation orientation;

  private:
    Dims dims_;
    int channels_ = 1;
    Spacing spacing_;
    std::vector<float> data_;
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
