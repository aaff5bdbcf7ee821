#pragma once
// A CPU ray caster for tests, written independently of the shader generator: the same camera,
// jitter, step, features, network, lighting and compositing as the generated GLSL, on float
// voxels (the GL path reads unorm16 texels) and without empty-space skipping.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "common/features/feature_spec.h"
#include "common/features/features.h"
#include "common/learning/weight_set.h"
#include "common/paint/opacity_ramp.h"
#include "common/volume/volume.h"
#include "renderer/orbit_camera.h"
#include "renderer/volume_renderer.h"

namespace volpaint::test {

class ReferenceRayCaster {
  public:
    ReferenceRayCaster(const Volume& v, const FeatureSpec& spec, const WeightSet& w,
                       glm::vec3 colour, float opacity, OpacityRamp ramp = {})
        : v_(v), spec_(spec), w_(w), colour_(colour), opacity_(opacity), opacity_ramp_(ramp) {
        const Dims d = v.dims();
        const Spacing s = v.spacing();
        n_ = glm::vec3(float(d.x), float(d.y), float(d.z));
        const glm::vec3 mm = n_ * glm::vec3(s.x, s.y, s.z);
        extent_ = mm / std::max({mm.x, mm.y, mm.z});
        const auto [lo, hi] = v.value_range();
        const float per_mm = (hi - lo) / std::min({s.x, s.y, s.z});
        ramp_ = {0.01f * per_mm, 0.04f * per_mm};
    }

    // RGB8, rows top-down, as VolumeRenderer::read_rgb returns them.
    std::vector<std::uint8_t> render(const OrbitCamera& camera, const RenderSettings& rs, int w,
                                     int h) const {
        std::vector<std::uint8_t> out(std::size_t(w) * h * 3);
        const glm::mat4 inv = glm::inverse(camera.view_projection(float(w) / float(h)));
        const glm::vec3 voxel = extent_ / n_;
        const float step = rs.step_voxels * std::min({voxel.x, voxel.y, voxel.z});
        const int max_steps = int(std::ceil(glm::length(extent_) / step)) + 2;
        for (int py = 0; py < h; ++py)
            for (int px = 0; px < w; ++px) {
                const glm::vec3 c = pixel(inv, px, py, w, h, step, max_steps, rs);
                for (int k = 0; k < 3; ++k)
                    out[(std::size_t(h - 1 - py) * w + px) * 3 + k] =
                        std::uint8_t(std::lround(255.0f * std::clamp(c[k], 0.0f, 1.0f)));
            }
        return out;
    }

  private:
    // The shader's own pixel hash, uint pixel_hash(uint x, uint y): GLSL that is also C++.
    struct Glsl {
        using uint = std::uint32_t;
#include "renderer/shaders/pixel_hash.glsl"
    };

    static float jitter_of(std::uint32_t x, std::uint32_t y) {
        return float(Glsl{}.pixel_hash(x, y) & 65535u) / 65536.0f;
    }

    // The packed tap texture at p: trilinear over clamped texels of the shifted volume.
    float tap(glm::vec3 p, Offset o) const {
        const Dims d = v_.dims();
        const glm::vec3 c = p * n_ - 0.5f;
        const glm::vec3 f = glm::floor(c), t = c - f;
        float sum = 0;
        for (int k = 0; k < 8; ++k) {
            const glm::ivec3 corner = glm::ivec3(f) + glm::ivec3(k & 1, (k >> 1) & 1, k >> 2);
            const auto texel = [](int i, std::int64_t n) {
                return std::clamp<std::int64_t>(i, 0, n - 1);
            };
            const std::int64_t x = texel(int(texel(corner.x, d.x)) + o.dx, d.x);
            const std::int64_t y = texel(int(texel(corner.y, d.y)) + o.dy, d.y);
            const std::int64_t z = texel(int(texel(corner.z, d.z)) + o.dz, d.z);
            const float wgt = ((k & 1) ? t.x : 1 - t.x) * (((k >> 1) & 1) ? t.y : 1 - t.y) *
                              ((k >> 2) ? t.z : 1 - t.z);
            sum += wgt * v_.at(x, y, z);
        }
        return sum;
    }

    // One network input at texture coordinate p, from the packed taps as the shader reads them.
    float input_at(const FeatureInput& in, glm::vec3 p, glm::vec3 grad) const {
        switch (in.kind) {
            case InputKind::Tap:
                return tap(p, in.offset);
            case InputKind::GradientMagnitude:
                return glm::length(grad);
            case InputKind::Position:
            case InputKind::PositionSquared:
            case InputKind::PositionSine:
            case InputKind::PositionCosine:
                break;
        }
        const int a = in.axis;  // clamped to the voxel centres, as the taps are
        return axis_input(in, std::clamp((p[a] * n_[a] - 0.5f) / (n_[a] - 1), 0.0f, 1.0f));
    }

    glm::vec4 sample(glm::vec3 p, glm::vec3 rd, const RenderSettings& rs) const {
        const Spacing s = v_.spacing();
        const glm::vec3 half_inv(0.5f / s.x, 0.5f / s.y, 0.5f / s.z);
        const glm::vec3 grad = glm::vec3(tap(p, {1, 0, 0}) - tap(p, {-1, 0, 0}),
                                         tap(p, {0, 1, 0}) - tap(p, {0, -1, 0}),
                                         tap(p, {0, 0, 1}) - tap(p, {0, 0, -1})) *
                               half_inv;
        std::vector<float> f;
        for (const FeatureInput& in : spec_.inputs()) f.push_back(input_at(in, p, grad));
        const float corrected = 1.0f - std::pow(1.0f - opacity_, rs.step_voxels);
        const float alpha = opacity_ramp_(w_.evaluate(f)) * corrected;
        const float m = glm::length(grad);
        const float d = std::abs(glm::dot(grad / std::max(m, 1e-20f), rd));
        const glm::vec3 lit =
            colour_ * (rs.light.x + rs.light.y * d) + glm::vec3(rs.light.z * std::pow(d, 32.0f));
        const float e = std::clamp((m - ramp_.x) / (ramp_.y - ramp_.x), 0.0f, 1.0f);
        const glm::vec3 shaded = glm::mix(colour_, lit, e * e * (3 - 2 * e));
        const float a = std::min(alpha, 1.0f);
        return {shaded * a, a};
    }

    glm::vec3 pixel(const glm::mat4& inv, int px, int py, int w, int h, float step, int max_steps,
                    const RenderSettings& rs) const {
        const glm::vec2 ndc = glm::vec2((px + 0.5f) / w, (py + 0.5f) / h) * 2.0f - 1.0f;
        const glm::vec4 near = inv * glm::vec4(ndc, -1, 1), far = inv * glm::vec4(ndc, 1, 1);
        const glm::vec3 ro = glm::vec3(near) / near.w;
        const glm::vec3 rd = glm::normalize(glm::vec3(far) / far.w - ro);
        const glm::vec3 inv_rd = 1.0f / rd;
        const glm::vec3 a = (-0.5f * extent_ - ro) * inv_rd, b = (0.5f * extent_ - ro) * inv_rd;
        const glm::vec3 lo = glm::min(a, b), hi = glm::max(a, b);
        const float t0 = std::max({lo.x, lo.y, lo.z, 0.0f}), t1 = std::min({hi.x, hi.y, hi.z});
        float t = t0 + step * (rs.jitter ? jitter_of(px, py) : 0.0f);
        glm::vec4 acc(0.0f);
        for (int i = 0; i < max_steps; ++i) {
            if (t > t1 || acc.a > 0.98f) break;
            const glm::vec3 p = (ro + rd * t) / extent_ + 0.5f;
            const glm::vec4 c = sample(p, rd, rs);
            acc += (1.0f - acc.a) * c;
            t += step;
        }
        return glm::vec3(acc) + (1.0f - acc.a) * rs.background;
    }

    const Volume& v_;
    FeatureSpec spec_;
    WeightSet w_;
    glm::vec3 colour_;
    float opacity_;
    OpacityRamp opacity_ramp_;
    glm::vec3 n_, extent_;
    glm::vec2 ramp_;
};

}  // namespace volpaint::test
