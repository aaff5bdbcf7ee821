#pragma once
// A stroke file as the trainer reads it: the volpaint-strokes/1 strokes plus which material they
// paint. A file may carry an optional "material": {"name", "colour": [r, g, b], "opacity"} object
// (ignored by other readers of the format); without it the material is named by the file's "task".
// Files are applied in order: a file naming the live material adds to it, a file naming another
// material freezes the live one and starts that material.
#include <array>
#include <optional>
#include <span>
#include <string>

#include "common/paint/material.h"
#include "common/paint/material_palette.h"
#include "common/paint/paint_layer.h"
#include "common/paint/strokes.h"

namespace volpaint {

struct StrokeScript {
    std::string path;
    std::string material;                        // the material's name
    std::optional<std::array<float, 3>> colour;  // as the file gives them, if it does
    std::optional<float> opacity;
    StrokeFile file;

    // The look of this script's material after materials of the colours `used`: the file's
    // choices over the defaults.
    MaterialStyle style_for(std::span<const Rgb> used) const;
};

// Throws StrokeError naming the file for unreadable or malformed files.
StrokeScript read_stroke_script(const std::string& path);

// Throws StrokeError naming the first file that would start a material past kMaxMaterials
// (common/paint/material.h), before anything is painted: files apply in order, and each file
// naming another material than the one before it starts a new one.
void check_material_count(std::span<const StrokeScript> scripts);

// Throws StrokeError naming the first file after which its material would hold more painted
// voxels (training samples) than kMaxPaintedVoxels (common/paint/paint_layer.h), counted on a
// layer of `dims` before anything is painted or sampled.
void check_painted_voxels(std::span<const StrokeScript> scripts, Dims dims);

// Default look of a material after materials of the colours `used`: the palette's next colour
// (common/paint/material_palette.h), the first opaque, later ones faint context.
MaterialStyle default_style(std::span<const Rgb> used, const std::string& name);

}  // namespace volpaint
