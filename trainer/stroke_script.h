#pragma once
// A stroke file as the trainer reads it: the volpaint-strokes/1 strokes plus which material they
// paint. A file may carry an optional "material": {"name", "colour": [r, g, b], "opacity"} object
// (ignored by other readers of the format); without it the material is named by the file's "task".
// Files are applied in order: a file naming the live material adds to it, a file naming another
// material freezes the live one and starts that material.
#include <string>
#include <vector>

#include "common/material.h"
#include "common/strokes.h"

namespace volpaint {

struct StrokeScript {
    std::string path;
    MaterialStyle style;
    bool style_given = false;  // colour/opacity came from the file rather than defaults
    StrokeFile file;
};

// Throws StrokeError naming the file for unreadable or malformed files.
StrokeScript read_stroke_script(const std::string& path, std::size_t material_index);

// Default look of the n-th material: the first opaque pink, later ones faint context colours.
MaterialStyle default_style(std::size_t material_index, const std::string& name);

}  // namespace volpaint
