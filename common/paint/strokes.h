#pragma once
// Scripted painting, format volpaint-strokes/1 (../shared/bench/README.md): disks in axis-aligned
// slices, applied in order, later strokes overwriting earlier ones.
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "common/volume/volume.h"

namespace volpaint {

enum class Paint : std::uint8_t { None = 0, Material = 1, Background = 2 };

struct Stroke {
    int axis = 2;                          // the axis normal to the painted slice
    std::array<std::int64_t, 3> center{};  // voxel index [i, j, k], i fastest
    double radius = 0;  // voxels with in-plane distance^2 <= radius^2; at most max_stroke_radius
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
// The text of the stroke file `path`, read no further than a little past kMaxStrokeFileBytes
// (common/paint/paint_limits.h); throws StrokeError naming the file when it cannot be read, is
// not a regular file or is larger.
std::string read_stroke_text(const std::string& path);

// The largest radius a stroke may have on a volume of `dims`: the volume's largest extent in
// voxels. A disk of that radius already covers most of its slice; a larger one is a typing error
// (a radius of 10 000 painted whole slices of both paints and training diverged).
std::int64_t max_stroke_radius(const Dims& dims);
// Empty when `stroke` makes sense on a volume of `dims`; else why not, naming the limit.
std::string stroke_problem(const Stroke& stroke, const Dims& dims);
// Throws StrokeError naming `name`, the stroke's index and the reason for the first stroke of
// `file` that does not make sense on the volume.
void check_strokes(const StrokeFile& file, const Dims& dims, const std::string& name);
// Parses text; `name` is what messages call the source.
StrokeFile parse_strokes(const std::string& text, const std::string& name);

}  // namespace volpaint
