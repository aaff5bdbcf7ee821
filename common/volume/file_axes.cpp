#include "common/volume/file_axes.h"

#include <algorithm>
#include <optional>

#include "common/volume/reorient.h"

namespace volpaint {

namespace {

std::int64_t extent(const Dims& d, int axis) {
    return axis == 0 ? d.x : axis == 1 ? d.y : d.z;
}

}  // namespace

FileAxes file_axes(const VoxelFileLayout& file, bool keep_file_axes) {
    const std::array<std::int64_t, 3> file_step{1, file.dims.x, file.dims.x * file.dims.y};
    std::optional<RasReordering> r;
    if (!keep_file_axes) r = closest_ras_reordering(file.orientation, file.spacing, file.dims);
    const AxisCodes order = r ? r->order : AxisCodes{};
    FileAxes axes;
    for (int c = 0; c < 3; ++c) {
        axes.step[order.world[c]] = order.negative[c] ? -file_step[c] : file_step[c];
        if (order.negative[c]) axes.base += (extent(file.dims, c) - 1) * file_step[c];
    }
    axes.plane_axis = order.world[2];
    axes.planes_descending = order.negative[2];
    axes.spacing = r ? r->spacing : file.spacing;
    axes.orientation = r ? r->orientation : file.orientation;
    axes.dims = r ? r->dims : file.dims;
    return axes;
}

void swap_elements(std::span<std::byte> bytes, std::size_t element) {
    if (element < 2) return;
    for (std::size_t at = 0; at + element <= bytes.size(); at += element)
        std::reverse(bytes.begin() + static_cast<std::ptrdiff_t>(at),
                     bytes.begin() + static_cast<std::ptrdiff_t>(at + element));
}

}  // namespace volpaint
