#include "common/classify/slice_geometry.h"

namespace volpaint {

std::array<std::int64_t, 3> slice_voxel(int axis, std::int64_t index, std::int64_t u,
                                        std::int64_t v) {
    switch (axis) {
        case 0:
            return {index, u, v};
        case 1:
            return {u, index, v};
        default:
            return {u, v, index};
    }
}

std::array<std::int64_t, 2> slice_size(Dims d, int axis) {
    switch (axis) {
        case 0:
            return {d.y, d.z};
        case 1:
            return {d.x, d.z};
        default:
            return {d.x, d.y};
    }
}

}  // namespace volpaint
