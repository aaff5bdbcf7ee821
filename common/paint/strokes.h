#pragma once
// Scripted painting, format volpaint-strokes/1 (../shared/bench/README.md): disks in axis-aligned
// slices, applied in order, later strokes overwriting earlier ones.
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace volpaint {

enum class Paint : std::uint8_t { None = 0, Material = 1, Background = 2 };

struct Stroke {
    int axis = 2;                          // the axis normal to the painted slice
    std::array<std::int64_t, 3> center{};  // voxel index [i, j, k], i fastest
    double radius = 0;                     // voxels with in-plane distance^2 <= radius^2
    Paint paint = Paint::Material;
    bool operator==(const Stroke&) const = default;
};

// {"axis": 0..2, "center": [i, j, k], "radius": r >= 0, "paint": "material" | "background" |
// "erase"}: one stroke in a stroke file (which refuses "erase") and in a session.
void to_json(nlohmann::json& j, const Stroke& stroke);
// Throws std::invalid_argument naming the missing or bad field.
void from_json(const nlohmann::json& j, Stroke& stroke);

struct StrokeFile {
    std::string volume;        // e.g. "ch2.nii.gz" (informative)
    std::string task;          // e.g. "brain"
    std::string ground_truth;  // e.g. "ch2bet.nii.gz > 0"
    std::vector<Stroke> strokes;
};

// Thrown for unreadable or malformed stroke files; the message names the file and the reason.
class StrokeError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

StrokeFile read_strokes(const std::string& path);
// Parses text; `name` is what messages call the source.
StrokeFile parse_strokes(const std::string& text, const std::string& name);

}  // namespace volpaint
