#pragma once
// What a painting session produces, written the same way from the window and from headless runs.
// The volume exports read an ExportSource (trainer/batch/export_source.h), so the window runs them
// on a worker; a progress callback that throws stops them, and the file being written is left out.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "trainer/batch/export_source.h"
#include "trainer/engine/slice_image.h"

namespace volpaint {

class Engine;

// Called on the exporting thread for each file an export writes: with 0 when it starts on the
// file, then with the fraction of it done (classified, then written), 1 once it is complete.
using ExportProgress = std::function<void(const std::string& file, double fraction)>;

// Float32 probability NIfTI of every material with weights, on the volume's grid and geometry:
// the first at `path`, the others at `path` with "-<name>" before the extension. A name ending
// in .nii.gz is compressed (on every core), one ending in .nii is not (faster, larger).
void export_probabilities(const ExportSource& source, const std::string& path,
                          const ExportProgress& progress = {});
// A uint8 label NIfTI: 0 none, k = material k where its p >= 0.5; where several are, the one
// listed later wins (kLabelOrderRule: a thalamus painted after the brain keeps its voxels).
void export_labels(const ExportSource& source, const std::string& path,
                   const ExportProgress& progress = {});
// Each material's surface at its opacity ramp's centre, smoothed, in world mm, as binary STL
// or OBJ by the extension (common/mesh/surface_mesh.h): for 3-D printing, Slicer and MeshLab.
// The first at `path`, the others with "-<name>" before the extension.
void export_meshes(const ExportSource& source, const std::string& path,
                   const ExportProgress& progress = {});
// Every material's newest weights with the feature spec and each material's style, as the
// volpaint-weights/1 JSON the renderer reads with --weights (renders the same as served).
void export_weights(const ExportSource& source, const std::string& path);
// Each material's x, y, z slices as PNG: the grey slice with paint beside the classified slice
// and its colour bar; at `at` (the window: the slices on screen), else where it was painted most
// (headless), else the middle.
void export_slices(const Engine& engine, const std::string& folder,
                   const std::optional<std::array<std::int64_t, 3>>& at = std::nullopt);
// export_slices in two halves: the images, made from the engine (milliseconds), and their PNG
// files, written on a worker by the window (each file is written atomically, fsync included).
struct NamedImage {
    std::string name;  // file name inside the folder
    RgbImage image;
};
std::vector<NamedImage> slice_images(const Engine& engine,
                                     const std::optional<std::array<std::int64_t, 3>>& at);
void write_slice_images(const std::string& folder, const std::vector<NamedImage>& images);

}  // namespace volpaint
