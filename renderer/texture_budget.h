#pragma once
// How much texture memory a scene may take. On a GPU that is the card's memory; on a software
// rasteriser (llvmpipe) textures live in the renderer's own RAM, beside the volume and the
// working buffers, so the budget is what keeps a 512^3 scene inside a render PC's memory. What
// does not fit is made smaller (baked textures in 8 bits) or not offered (the live shader path's
// tap textures: the bake path needs none).
#include <cstddef>
#include <optional>
#include <string>

#include "renderer/gl_functions.h"

namespace volpaint {

struct TextureBudget {
    std::size_t bytes = 0;
    std::string source;  // how it was chosen, for the log: "--texture-budget", "3/4 of ..."
};

// The default where the driver says nothing of its memory: a 512^3 scene with one material
// then stays under 2 GB of renderer memory (volume 0.5 GB, its baked texture 0.5 GB).
constexpr std::size_t kDefaultTextureBudget = std::size_t(768) << 20;

// `flag_mib` (--texture-budget) when given; else 3/4 of the dedicated memory the driver reports
// (GL_NVX_gpu_memory_info); else kDefaultTextureBudget.
TextureBudget texture_budget_of(const GlFunctions& gl, std::optional<double> flag_mib);

// "768 MiB": how budgets and texture sizes are written in the log.
std::string mebibytes(std::size_t bytes);

}  // namespace volpaint
