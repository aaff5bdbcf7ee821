#pragma once
// Where the user left the window: the slices shown, the brush, each slicer's zoom and pan, the
// view mode and the grey window. Saved with the session so that opening a volume again puts the
// user back where they were; absent in sessions from headless runs and from before this field.
// Loading checks each field's type and the enumerations' names; whether the values fit the
// volume (a slice past its end) is the window's to clamp, since a session may outlive a resample.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace volpaint {

struct SlicerPose {
    float zoom = 1;
    float pan_x = 0, pan_y = 0;  // screen pixels the image is moved by
    bool operator==(const SlicerPose&) const = default;
};

struct SessionView {
    std::array<std::int64_t, 3> cursor{};  // the voxel where the three slices meet
    float brush_radius = 3;
    std::string paint = "material";     // "material" or "not material"
    std::string tool = "brush";         // "brush" or "eraser"
    std::string mode = "side by side";  // "side by side", "overlay" or "uncertainty"
    std::size_t shown_material = 0;
    std::array<SlicerPose, 3> slicers{};              // sagittal, coronal, axial
    std::optional<std::array<float, 2>> grey_window;  // lo, hi; none: the automatic window
    bool operator==(const SessionView&) const = default;
};

void to_json(nlohmann::json& j, const SessionView& v);
// Throws std::invalid_argument naming the field.
void from_json(const nlohmann::json& j, SessionView& v);

}  // namespace volpaint
