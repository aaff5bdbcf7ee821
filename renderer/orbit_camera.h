#pragma once
// An orbit camera around the volume's centre, z up. The volume's box is centred at the origin
// with its longest side 1 (world units = millimetres / longest extent).
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "renderer/view_input.h"

namespace volpaint {

struct OrbitCamera {
    float azimuth_deg = 90;  // 0: looking from +x towards the centre, 90: from +y
    float elevation_deg = 20;
    float distance = 2.5f;
    float fov_deg = 35;

    glm::vec3 eye() const;
    glm::mat4 view_projection(float aspect) const;
    // Drag rotates (0.3 degrees per pixel), wheel zooms (10% per click).
    void apply(const InputDelta& input);
};

}  // namespace volpaint
