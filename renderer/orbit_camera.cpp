#include "renderer/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace volpaint {

glm::vec3 OrbitCamera::eye() const {
    const float az = glm::radians(azimuth_deg), el = glm::radians(elevation_deg);
    return distance *
           glm::vec3(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
}

glm::mat4 OrbitCamera::view_projection(float aspect) const {
    OrbitCamera c = *this;
    c.elevation_deg = std::clamp(elevation_deg, -89.5f, 89.5f);
    const glm::mat4 view = glm::lookAt(c.eye(), glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, 1.0f));
    const float near = std::max(0.01f, distance - 2.0f);
    const glm::mat4 projection =
        glm::perspective(glm::radians(fov_deg), aspect, near, distance + 2.0f);
    return projection * view;
}

void OrbitCamera::apply(const InputDelta& input) {
    azimuth_deg -= 0.3f * float(input.drag_x);
    elevation_deg = std::clamp(elevation_deg + 0.3f * float(input.drag_y), -89.0f, 89.0f);
    distance = std::clamp(distance * std::pow(0.9f, float(input.scroll)), 0.3f, 20.0f);
}

}  // namespace volpaint
