#pragma once
// The voxel-to-world matrix of a volume, to and from its NIfTI-style Orientation. World is
// NIfTI's RAS+ (x to the right, y to the front, z up, millimetres): readers of LPS formats (DICOM,
// NRRD in LPS space, MetaImage) negate the first two rows before they store a matrix here.
#include <array>
#include <optional>

#include "common/volume/volume.h"

namespace volpaint {

// Rows of the 3 x 4 affine: world = M * (i, j, k, 1), voxel indices from 0.
using Affine = std::array<std::array<double, 4>, 3>;

// NIfTI's choice: the sform when sform_code > 0, else the qform when qform_code > 0, else the
// spacing alone (NIfTI's "method 1", an unrotated grid at the origin).
Affine voxel_to_world(const Orientation& orientation, const Spacing& spacing);

// An Orientation holding `affine` as both sform (exactly, in float) and qform (its rotation as a
// quaternion, qfac = -1 for a left-handed grid), both with code 1 (scanner anatomical), so
// exports and NIfTI readers that prefer either form see the same geometry.
Orientation orientation_from_affine(const Affine& affine);

// For each voxel axis: the world axis (0 x, 1 y, 2 z) it runs closest to, and whether it runs
// towards -world. Greedy on the largest direction cosine first, so the axes form a permutation
// (as nibabel's io_orientation); what reorienting to RAS and the slicers' frames both follow.
struct AxisCodes {
    std::array<int, 3> world{0, 1, 2};
    std::array<bool, 3> negative{false, false, false};
    bool identity() const {
        return world == std::array<int, 3>{0, 1, 2} && !negative[0] && !negative[1] && !negative[2];
    }
};
// Nullopt when a column is zero: no direction to follow.
std::optional<AxisCodes> closest_world_axes(const Affine& affine);

// Where voxel (i, j, k) is in the world (fractional indices between centres).
std::array<double, 3> world_of(const Affine& m, double i, double j, double k);

// The column lengths of the affine: the voxel size along i, j and k.
Spacing spacing_of(const Affine& affine);

}  // namespace volpaint
