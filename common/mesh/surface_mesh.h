#pragma once
// A material's surface as a triangle mesh, for 3-D printing and for 3D Slicer or MeshLab: VTK's
// flying edges at a probability threshold (the material's opacity ramp's centre), windowed-sinc
// smoothing, in world millimetres (the volume's voxel-to-world matrix), written as binary STL or
// OBJ by the file's extension. VTK stays behind this one header: only surface_mesh.cpp
// includes it.
#include <array>
#include <cstdint>
#include <span>
#include <string>

#include "common/volume/orientation.h"
#include "common/volume/volume.h"

namespace volpaint {

struct MeshOptions {
    float threshold = 0.5f;
    int smoothing_iterations = 20;  // 0: none
};

struct MeshSummary {
    std::int64_t points = 0, triangles = 0;
    std::array<double, 6> bounds{};  // world mm: x min, x max, y min, y max, z min, z max
};

// Throws std::invalid_argument naming `path` for an extension other than .stl or .obj or a
// probability of the wrong size, std::runtime_error when the surface is empty or unwritable.
MeshSummary write_surface_mesh(const std::string& path, std::span<const float> probability,
                               const Dims& dims, const Affine& voxel_to_world,
                               const MeshOptions& options = {});

}  // namespace volpaint
