#pragma once
// How a slicer shows its plane the right way round. Slices are cut along voxel axes, but shown in
// a fixed anatomical orientation from the volume's voxel-to-world matrix (NIfTI sform/qform, RAS+):
// sagittal with anterior to the right, coronal and axial with the patient's right on the screen's
// left (radiological, the default, as ITK-SNAP and 3D Slicer show) or right (neurological, as
// FSL's and SPM's users often want); superior, or anterior for axial, up. An LAS and an RAS copy
// of one scan then look the same, and a stroke at a spot on screen lands on the same anatomy.
#include <array>
#include <cstdint>
#include <string>

#include "common/volume/orientation.h"

namespace volpaint {

enum class Convention { Radiological, Neurological };
Convention parse_convention(const std::string& text);  // throws std::invalid_argument

// Anatomical planes, the order of the trainer's slicers.
enum class Plane { Sagittal = 0, Coronal = 1, Axial = 2 };

struct SliceFrame {
    int normal = 2;         // the voxel axis normal to the plane: the slice index runs along it
    int right = 0, up = 1;  // the voxel axes along the screen's right and up
    bool right_flipped = false, up_flipped = false;  // their index falls that way
    // Edge labels: the screen's left and right ends, its top and bottom ("R", "L", "A", ...).
    std::array<char, 2> horizontal{'?', '?'}, vertical{'?', '?'};
};

// The voxel axes' world axes (closest_world_axes); a matrix with no direction shows the
// slices in voxel order.
AxisCodes axis_codes(const Affine& voxel_to_world);

SliceFrame slice_frame(const AxisCodes& codes, Plane plane, Convention convention);

// Screen fractions (sx right, sy down, in [0, 1] over the drawn image) to the fractions along
// the slice's own (lower, higher) in-plane voxel axes, as common/classify/slice_geometry.h lays
// slices out; and back.
std::array<float, 2> slice_fractions(const SliceFrame& f, float sx, float sy);
std::array<float, 2> screen_fractions(const SliceFrame& f, float fa, float fb);

}  // namespace volpaint
