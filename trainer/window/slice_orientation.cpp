#include "trainer/window/slice_orientation.h"

#include <cmath>
#include <stdexcept>

namespace volpaint {

Convention parse_convention(const std::string& text) {
    if (text == "radiological") return Convention::Radiological;
    if (text == "neurological") return Convention::Neurological;
    throw std::invalid_argument("convention '" + text + "': expected radiological or neurological");
}

AxisCodes axis_codes(const Affine& m) {
    return closest_world_axes(m).value_or(AxisCodes{});
}

namespace {
// The voxel axis along world axis w, and whether its index runs towards -w.
std::pair<int, bool> voxel_axis_along(const AxisCodes& c, int w) {
    for (int v = 0; v < 3; ++v)
        if (c.world[v] == w) return {v, c.negative[v]};
    return {w, false};
}

}  // namespace

SliceFrame slice_frame(const AxisCodes& c, Plane plane, Convention convention) {
    // Screen right as a world direction (axis, sign), and screen up.
    int right_w = 1, up_w = 2;
    bool right_positive = true;
    switch (plane) {
        case Plane::Sagittal:
            right_w = 1, up_w = 2;
            break;  // anterior right, superior up
        case Plane::Coronal:
            right_w = 0, up_w = 2;
            break;
        case Plane::Axial:
            right_w = 0, up_w = 1;
            break;  // anterior up
    }
    // RAS+: world +x is the patient's right. Radiological puts it on the screen's left.
    if (right_w == 0) right_positive = convention == Convention::Neurological;
    const int normal_w = 3 - right_w - up_w;
    SliceFrame f;
    f.normal = voxel_axis_along(c, normal_w).first;
    const auto [right, right_negative] = voxel_axis_along(c, right_w);
    const auto [up, up_negative] = voxel_axis_along(c, up_w);
    f.right = right;
    f.up = up;
    f.right_flipped = right_negative == right_positive;
    f.up_flipped = up_negative;
    static constexpr char kMinus[] = {'L', 'P', 'I'}, kPlus[] = {'R', 'A', 'S'};
    f.horizontal = right_positive ? std::array<char, 2>{kMinus[right_w], kPlus[right_w]}
                                  : std::array<char, 2>{kPlus[right_w], kMinus[right_w]};
    f.vertical = {kPlus[up_w], kMinus[up_w]};
    return f;
}

std::array<float, 2> slice_fractions(const SliceFrame& f, float sx, float sy) {
    const float along_right = f.right_flipped ? 1 - sx : sx;
    const float along_up = f.up_flipped ? sy : 1 - sy;
    // The slice's lower in-plane axis is its texture's horizontal one.
    return f.right < f.up ? std::array<float, 2>{along_right, along_up}
                          : std::array<float, 2>{along_up, along_right};
}

std::array<float, 2> screen_fractions(const SliceFrame& f, float fa, float fb) {
    const float along_right = f.right < f.up ? fa : fb;
    const float along_up = f.right < f.up ? fb : fa;
    return {f.right_flipped ? 1 - along_right : along_right,
            f.up_flipped ? along_up : 1 - along_up};
}

}  // namespace volpaint
