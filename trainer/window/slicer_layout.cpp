#include "trainer/window/slicer_layout.h"

#include <algorithm>

namespace volpaint {

SlicerGrid choose_slicer_grid(ImVec2 area, int count, float content_aspect) {
    count = std::max(count, 1);
    SlicerGrid best;
    float best_height = -1;  // of the content, fitted into a cell: what the user sees
    for (int columns = 1; columns <= count; ++columns) {
        const int rows = (count + columns - 1) / columns;
        if (columns > 1 && (columns - 1) * rows >= count) continue;  // an empty column
        const ImVec2 cell{area.x / float(columns), area.y / float(rows)};
        const float height = std::min(cell.y, cell.x / content_aspect);
        if (height > best_height) {
            best_height = height;
            best = {columns, rows, cell};
        }
    }
    return best;
}

std::array<bool, 3> slicers_to_show(const Dims& dims) {
    const std::array<std::int64_t, 3> extent{dims.x, dims.y, dims.z};
    std::array<bool, 3> shown{};
    bool any = false;
    for (int axis = 0; axis < 3; ++axis) {
        shown[axis] = extent[(axis + 1) % 3] > 1 && extent[(axis + 2) % 3] > 1;
        any |= shown[axis];
    }
    return any ? shown : std::array<bool, 3>{true, true, true};
}

}  // namespace volpaint
