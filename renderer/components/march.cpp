#include "renderer/components/march.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>

#include "renderer/volume_renderer.h"

namespace volpaint {

std::string March::declarations() const {
    std::string s = "const int kOccupancyWords = " + std::to_string(kOccupancyWords) +
                    ";  // renderer/occupancy.h\n";
    for (const Uniform* u :
         {&inv_view_proj_, &viewport_, &box_min_, &box_max_, &tex_scale_, &tex_offset_, &step_,
          &jitter_, &max_steps_, &cut0_, &cut1_, &background_})
        s += u->declaration();
    s += occupancy_.declaration("kOccupancyWords");
    return s + brick_count_.declaration() + brick_scale_.declaration() + skip_empty_.declaration();
}

std::string March::lighting_declarations(const ShaderLayout& l) const {
    return l.shading ? light_.declaration() + gradient_ramp_.declaration() : std::string();
}

void March::locate(const UniformLookup& at) {
    for (Uniform* u : {&inv_view_proj_, &viewport_, &box_min_, &box_max_, &tex_scale_, &tex_offset_,
                       &step_, &jitter_, &max_steps_, &cut0_, &cut1_, &background_, &occupancy_,
                       &brick_count_, &brick_scale_, &skip_empty_, &light_, &gradient_ramp_})
        u->locate(at);
}

void March::set_frame(const GlFunctions& gl, const OrbitCamera& camera, const RenderSettings& rs,
                      int w, int h, const MarchGeometry& g, float ratio) const {
    const glm::mat4 inverse = glm::inverse(camera.view_projection(float(w) / float(h)));
    gl.UniformMatrix4fv(inv_view_proj_.location(), 1, GL_FALSE, glm::value_ptr(inverse));
    gl.Uniform2f(viewport_.location(), float(w), float(h));
    const glm::vec3 box_min = rs.skip_empty ? g.occupied_min : -0.5f * g.extent;
    const glm::vec3 box_max = rs.skip_empty ? g.occupied_max : 0.5f * g.extent;
    gl.Uniform3fv(box_min_.location(), 1, glm::value_ptr(box_min));
    gl.Uniform3fv(box_max_.location(), 1, glm::value_ptr(box_max));
    gl.Uniform1i(skip_empty_.location(), rs.skip_empty ? 1 : 0);
    const glm::vec3 tex_scale = 1.0f / g.extent;
    gl.Uniform3fv(tex_scale_.location(), 1, glm::value_ptr(tex_scale));
    gl.Uniform3f(tex_offset_.location(), 0.5f, 0.5f, 0.5f);
    // One voxel along the axis with the finest spacing, in world units.
    const glm::vec3 voxel = g.extent / glm::vec3(float(g.dims.x), float(g.dims.y), float(g.dims.z));
    const float step = ratio * std::min({voxel.x, voxel.y, voxel.z});
    gl.Uniform1f(step_.location(), step);
    gl.Uniform1f(jitter_.location(), rs.jitter ? 1.0f : 0.0f);
    gl.Uniform1i(max_steps_.location(), int(std::ceil(glm::length(g.extent) / step)) + 2);
    if (rs.cuts.size() > 2) throw std::invalid_argument("render settings: at most two cut planes");
    // A missing plane: with no plane at all nothing is cut; with one, the other cuts everywhere.
    const glm::vec4 never(0, 0, 0, 1), always(0, 0, 0, -1);
    const auto plane = [&](std::size_t i) {
        if (i < rs.cuts.size()) return glm::vec4(rs.cuts[i].normal, rs.cuts[i].offset);
        return rs.cuts.empty() ? never : always;
    };
    gl.Uniform4fv(cut0_.location(), 1, glm::value_ptr(plane(0)));
    gl.Uniform4fv(cut1_.location(), 1, glm::value_ptr(plane(1)));
    gl.Uniform3fv(background_.location(), 1, glm::value_ptr(rs.background));
    gl.Uniform3fv(light_.location(), 1, glm::value_ptr(rs.light));
    // Gradients below 1% of the value range per voxel are noise: leave those samples unlit.
    const float per_mm = g.value_width / std::min({g.spacing.x, g.spacing.y, g.spacing.z});
    gl.Uniform2f(gradient_ramp_.location(), 0.01f * per_mm, 0.04f * per_mm);
}

void March::set_occupancy(const GlFunctions& gl, const OccupancyMask& mask,
                          const OccupancyGrid& grid, const Dims& d) const {
    gl.Uniform1uiv(occupancy_.location(), kOccupancyWords, mask.data());
    gl.Uniform3i(brick_count_.location(), grid.count.x, grid.count.y, grid.count.z);
    gl.Uniform3f(brick_scale_.location(), float(d.x) / float(grid.size.x),
                 float(d.y) / float(grid.size.y), float(d.z) / float(grid.size.z));
}

}  // namespace volpaint
