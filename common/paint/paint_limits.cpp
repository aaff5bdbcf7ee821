#include "common/paint/paint_limits.h"

namespace volpaint {

std::string material_limit_reason() {
    return "at most " + std::to_string(kMaxMaterials) + " materials (a renderer bakes " +
           std::to_string(kMaxMaterials - 1) + " frozen ones and evaluates the live one)";
}

std::string painted_voxels_problem(std::int64_t painted) {
    if (painted <= kMaxPaintedVoxels) return "";
    return std::to_string(painted) + " painted voxels, more than the " +
           std::to_string(kMaxPaintedVoxels) + " training samples one material may have";
}

}  // namespace volpaint
