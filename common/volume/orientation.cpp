#include "common/volume/orientation.h"

#include <algorithm>
#include <cmath>

namespace volpaint {

namespace {

using Matrix3 = std::array<std::array<double, 3>, 3>;

double column_length(const Affine& m, int c) {
    return std::sqrt(m[0][c] * m[0][c] + m[1][c] * m[1][c] + m[2][c] * m[2][c]);
}

double determinant(const Matrix3& r) {
    return r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
           r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
           r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
}

Affine from_quaternion(const Orientation& o, const Spacing& s) {
    const double b = o.quatern_b, c = o.quatern_c, d = o.quatern_d;
    const double a = std::sqrt(std::max(0.0, 1.0 - (b * b + c * c + d * d)));
    const Matrix3 r = {{{a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)},
                        {2 * (b * c + a * d), a * a + c * c - b * b - d * d, 2 * (c * d - a * b)},
                        {2 * (b * d - a * c), 2 * (c * d + a * b), a * a + d * d - c * c - b * b}}};
    const double qfac = o.qfac < 0 ? -1.0 : 1.0;
    const std::array<double, 3> scale = {s.x, s.y, qfac * s.z};
    const std::array<double, 3> offset = {o.qoffset_x, o.qoffset_y, o.qoffset_z};
    Affine m{};
    for (int row = 0; row < 3; ++row) {
        for (int col = 0; col < 3; ++col) m[row][col] = r[row][col] * scale[col];
        m[row][3] = offset[row];
    }
    return m;
}

// NIfTI's nifti_mat44_to_quatern: the rotation of the column-normalised matrix (third column
// negated for a left-handed grid) as (b, c, d), choosing the numerically stable branch.
void set_quaternion(Matrix3 r, Orientation& o) {
    o.qfac = 1;
    if (determinant(r) < 0) {
        o.qfac = -1;
        for (auto& row : r) row[2] = -row[2];
    }
    double a = r[0][0] + r[1][1] + r[2][2] + 1, b, c, d;
    if (a > 0.5) {
        a = 0.5 * std::sqrt(a);
        b = 0.25 * (r[2][1] - r[1][2]) / a;
        c = 0.25 * (r[0][2] - r[2][0]) / a;
        d = 0.25 * (r[1][0] - r[0][1]) / a;
    } else {
        const double xd = 1 + r[0][0] - (r[1][1] + r[2][2]);
        const double yd = 1 + r[1][1] - (r[0][0] + r[2][2]);
        const double zd = 1 + r[2][2] - (r[0][0] + r[1][1]);
        if (xd > 1) {
            b = 0.5 * std::sqrt(xd);
            c = 0.25 * (r[0][1] + r[1][0]) / b;
            d = 0.25 * (r[0][2] + r[2][0]) / b;
            a = 0.25 * (r[2][1] - r[1][2]) / b;
        } else if (yd > 1) {
            c = 0.5 * std::sqrt(yd);
            b = 0.25 * (r[0][1] + r[1][0]) / c;
            d = 0.25 * (r[1][2] + r[2][1]) / c;
            a = 0.25 * (r[0][2] - r[2][0]) / c;
        } else {
            d = 0.5 * std::sqrt(zd);
            b = 0.25 * (r[0][2] + r[2][0]) / d;
            c = 0.25 * (r[1][2] + r[2][1]) / d;
            a = 0.25 * (r[1][0] - r[0][1]) / d;
        }
        if (a < 0) b = -b, c = -c, d = -d;  // NIfTI keeps a >= 0 and stores only b, c, d
    }
    o.quatern_b = static_cast<float>(b);
    o.quatern_c = static_cast<float>(c);
    o.quatern_d = static_cast<float>(d);
}

}  // namespace

Affine voxel_to_world(const Orientation& o, const Spacing& s) {
    if (o.sform_code > 0) {
        Affine m{};
        for (int row = 0; row < 3; ++row)
            for (int col = 0; col < 4; ++col) m[row][col] = o.srow[row][col];
        return m;
    }
    if (o.qform_code > 0) return from_quaternion(o, s);
    return {{{s.x, 0, 0, 0}, {0, s.y, 0, 0}, {0, 0, s.z, 0}}};
}

std::optional<AxisCodes> closest_world_axes(const Affine& m) {
    AxisCodes codes;
    std::array<bool, 3> axis_taken{}, world_taken{};
    for (int round = 0; round < 3; ++round) {
        double best = 0;
        int best_axis = -1, best_world = -1;
        for (int axis = 0; axis < 3; ++axis) {
            const double length = column_length(m, axis);
            for (int world = 0; world < 3; ++world) {
                const double cosine = length > 0 ? std::abs(m[world][axis]) / length : 0;
                if (!axis_taken[axis] && !world_taken[world] && cosine > best)
                    best = cosine, best_axis = axis, best_world = world;
            }
        }
        if (best_axis < 0) return std::nullopt;
        axis_taken[best_axis] = world_taken[best_world] = true;
        codes.world[best_axis] = best_world;
        codes.negative[best_axis] = m[best_world][best_axis] < 0;
    }
    return codes;
}

std::array<double, 3> world_of(const Affine& m, double i, double j, double k) {
    std::array<double, 3> w{};
    for (int row = 0; row < 3; ++row)
        w[row] = m[row][0] * i + m[row][1] * j + m[row][2] * k + m[row][3];
    return w;
}

Spacing spacing_of(const Affine& m) {
    return {static_cast<float>(column_length(m, 0)), static_cast<float>(column_length(m, 1)),
            static_cast<float>(column_length(m, 2))};
}

Orientation orientation_from_affine(const Affine& m) {
    Orientation o;
    o.qform_code = o.sform_code = 1;
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 4; ++col) o.srow[row][col] = static_cast<float>(m[row][col]);
    Matrix3 r{};
    for (int col = 0; col < 3; ++col) {
        const double length = column_length(m, col);
        for (int row = 0; row < 3; ++row) r[row][col] = length > 0 ? m[row][col] / length : 0;
    }
    set_quaternion(r, o);
    o.qoffset_x = static_cast<float>(m[0][3]);
    o.qoffset_y = static_cast<float>(m[1][3]);
    o.qoffset_z = static_cast<float>(m[2][3]);
    return o;
}

}  // namespace volpaint
