#include "common/volume/world_geometry.h"

#include <algorithm>
#include <cmath>

namespace volpaint {

namespace {
// NIfTI-1's method 2: rotation from the quaternion (b, c, d; a from unit length), the k column
// flipped by qfac, columns scaled by the pixel sizes, then the offset.
AffineRows from_qform(const Orientation& o, const Spacing& s) {
    const double b = o.quatern_b, c = o.quatern_c, d = o.quatern_d;
    const double a = std::sqrt(std::max(0.0, 1.0 - (b * b + c * c + d * d)));
    const double r[3][3] = {
        {a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)},
        {2 * (b * c + a * d), a * a + c * c - b * b - d * d, 2 * (c * d - a * b)},
        {2 * (b * d - a * c), 2 * (c * d + a * b), a * a + d * d - c * c - b * b}};
    const double scale[3] = {s.x, s.y, (o.qfac < 0 ? -1.0 : 1.0) * s.z};
    const double offset[3] = {o.qoffset_x, o.qoffset_y, o.qoffset_z};
    AffineRows m{};
    for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 3; ++col) m[row][col] = r[row][col] * scale[col];
        m[row][3] = offset[row];
    }
    return m;
}
}  // namespace

AffineRows voxel_to_world(const Volume& volume) {
    const Orientation& o = volume.orientation;
    AffineRows m{};
    if (o.sform_code > 0) {
        for (int row = 0; row < 3; ++row)
            for (int col = 0; col < 4; ++col) m[row][col] = o.srow[row][col];
        return m;
    }
    if (o.qform_code > 0) return from_qform(o, volume.spacing());
    const Spacing& s = volume.spacing();  // NIfTI's method 1: no orientation known
    m[0][0] = s.x;
    m[1][1] = s.y;
    m[2][2] = s.z;
    return m;
}

std::array<double, 3> world_of(const AffineRows& m, double i, double j, double k) {
    std::array<double, 3> w{};
    for (int row = 0; row < 3; ++row)
        w[row] = m[row][0] * i + m[row][1] * j + m[row][2] * k + m[row][3];
    return w;
}

}  // namespace volpaint
