#include "renderer/volume_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <glm/trigonometric.hpp>

#include "common/classify/classify.h"
#include "common/volume/in_memory_source.h"
#include "renderer/gl_check.h"
#include "renderer/interactive_step.h"

namespace volpaint {

namespace {
void set_volume_parameters(const GlFunctions& gl, GLenum target) {
    gl.TexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl.TexParameteri(target, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
}

GLenum texel_type(TexelFormat f) {
    return f == TexelFormat::Rgba16 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_BYTE;
}

// A texture of the volume's grid, its texels to come slab by slab (slab_upload).
GlTexture allocate_3d(const GlFunctions& gl, const Dims& d, TexelFormat f) {
    GlTexture t = make_texture(gl);
    gl.BindTexture(GL_TEXTURE_3D, t.id());
    set_volume_parameters(gl, GL_TEXTURE_3D);
    gl.TexImage3D(GL_TEXTURE_3D, 0, f == TexelFormat::Rgba16 ? GL_RGBA16 : GL_RGBA8, GLsizei(d.x),
                  GLsizei(d.y), GLsizei(d.z), 0, GL_RGBA, texel_type(f), nullptr);
    return t;
}

SlabSink slab_upload(const GlFunctions& gl, const GlTexture& t, const Dims& d, TexelFormat f) {
    return [&gl, id = t.id(), d, type = texel_type(f)](std::int64_t z0, std::int64_t z1,
                                                       const void* texels) {
        gl.BindTexture(GL_TEXTURE_3D, id);
        gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
        gl.TexSubImage3D(GL_TEXTURE_3D, 0, 0, 0, GLint(z0), GLsizei(d.x), GLsizei(d.y),
                         GLsizei(z1 - z0), GL_RGBA, type, texels);
    };
}

// Where a baked material's probabilities come from, plane range by plane range.
ProbabilityPlanes probability_planes(const Material& m, const RenderScene& scene) {
    if (m.probability)
        return [&p = *m.probability,
                plane = std::size_t(scene.volume->dims().x * scene.volume->dims().y)](
                   std::int64_t z0, std::int64_t z1, std::span<float> out) {
            std::memcpy(out.data(), p.data() + std::size_t(z0) * plane,
                        std::size_t(z1 - z0) * plane * sizeof(float));
        };
    if (m.weights)
        return [&m, &scene](std::int64_t z0, std::int64_t z1, std::span<float> out) {
            classify_planes(*scene.volume, scene.spec, *m.weights, z0, z1, out);
        };
    return [](std::int64_t, std::int64_t, std::span<float> out) {
        std::fill(out.begin(), out.end(), 0.0f);
    };
}

std::size_t sixteen_bit_texture_bytes(const ShaderLayout& layout, int baked, const Dims& d);

// Bricked: the atlas slots of every level-0 brick; else the whole textures.
std::size_t sixteen_bit_bytes(const ShaderLayout& layout, int baked, const Dims& d) {
    if (!layout.bricked) return sixteen_bit_texture_bytes(layout, baked, d);
    return BrickedVolume::slot_bytes(layout.tap_needs().texture_count(), baked,
                                     TexelFormat::Rgba16) *
           std::size_t(BrickGrid(d).brick_count());
}

// Bytes of a scene's textures with every one in 16 bits: those its layout samples the volume
// through (taps or colour) and one per baked material.
std::size_t sixteen_bit_texture_bytes(const ShaderLayout& layout, int baked, const Dims& d) {
    const std::size_t volume_textures = layout.spec.channels == 1
                                            ? std::size_t(layout.tap_needs().texture_count())
                                            : std::size_t(layout.live_hidden > 0);
    return (volume_textures + std::size_t(baked)) * std::size_t(d.count()) * 8;
}

// Streamed, the level-0 values are not all seen before the taps are packed: the texels span the
// stored type's whole range (exact for 8- and 16-bit integers), and for floats the held level's
// range grown by its width on either side (a finer voxel past that clamps).
ValueRange streamed_tap_range(const Volume& held, ValueRange range) {
    const ValueMap map = held.value_map();
    const auto mapped = [&](double lo, double hi) {
        const float a = map.value(lo), b = map.value(hi);
        return ValueRange{std::min(a, b), std::max(a, b)};
    };
    switch (held.stored_type()) {
        case DataType::UInt8:
            return mapped(0, 255);
        case DataType::Int8:
            return mapped(-128, 127);
        case DataType::UInt16:
            return mapped(0, 65535);
        case DataType::Int16:
            return mapped(-32768, 32767);
        default:
            return {range.lo - range.width(), range.hi + range.width()};
    }
}

int baked_count(const RenderScene& scene) {
    int baked = 0;
    for (const auto& m : scene.materials) baked += m.kind == MaterialKind::Baked;
    return baked;
}

double milliseconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
}
}  // namespace

VolumeRenderer::VolumeRenderer(GlContext& context)
    : context_(context),
      gl_(context.gl()),
      vertex_array_((context.make_current(), make_vertex_array(context.gl()))),
      budget_(texture_budget_of(gl_, std::nullopt)) {
    gl_.GetIntegerv(GL_MAX_FRAGMENT_UNIFORM_VECTORS, &fragment_uniform_vectors_);
    gl_.GetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_3d_texture_size_);
}

void VolumeRenderer::set_brick_mode(BrickMode mode) {
    brick_mode_ = mode;
    if (has_layout_) apply_scene();
}

void VolumeRenderer::set_texture_size_limit(std::optional<int> texels) {
    texture_size_limit_ = texels;
    if (has_layout_) apply_scene();
}

int VolumeRenderer::texture_size_limit() const {
    return texture_size_limit_ ? std::min(*texture_size_limit_, max_3d_texture_size_)
                               : max_3d_texture_size_;
}

// Auto bricks what whole textures cannot hold: wider than a 3-D texture, or over the budget
// even with 8-bit baked textures.
// A scene whose volume is a coarse level of a streamed source is always bricked.
bool VolumeRenderer::wants_bricks(const RenderScene& scene, const ShaderLayout& layout) const {
    if (scene.volume_level > 0) return true;
    if (brick_mode_ == BrickMode::Off || scene.volume->channels() != 1) return false;
    if (brick_mode_ == BrickMode::On) return true;
    const Dims d = scene.volume->dims();
    if (std::max({d.x, d.y, d.z}) > texture_size_limit()) return true;
    const std::size_t voxels = std::size_t(d.count());
    const std::size_t bytes = std::size_t(layout.tap_needs().texture_count()) * 8 * voxels +
                              std::size_t(baked_count(scene)) * 4 * voxels;
    return bytes > budget_.bytes;
}

// The atlas for this scene's textures, kept while the volume and its textures' shape are.
void VolumeRenderer::make_bricks(bool new_volume) {
    const int taps = layout_.tap_needs().texture_count(), baked = baked_count(scene_);
    if (new_volume || !bricks_ ||
        !bricks_->fits(taps, baked, baked_format_, budget_.bytes, texture_size_limit())) {
        bricks_.reset();  // before the new atlas is made: never two at once
        bricks_ = std::make_unique<BrickedVolume>(
            gl_, scene_.source ? scene_.source : std::make_shared<InMemorySource>(scene_.volume),
            scene_.volume, scene_.volume_level, scene_.spec, taps, baked, baked_format_, tap_range_,
            budget_.bytes, texture_size_limit());
        brick_levels_.clear();
    }
    std::vector<const Material*> materials;
    for (const auto& m : scene_.materials)
        if (m.kind == MaterialKind::Baked) materials.push_back(&m);
    bricks_->set_baked(materials);
}

// Where the baked materials show, from the probabilities baked at level 0 (and the transfer
// function and live network as in the static mask): the whole-texture path's mask there.
OccupancyMask VolumeRenderer::exact_baked_mask() const {
    OccupancyMask m = empty_mask();
    std::size_t b = 0;
    for (const auto& mat : scene_.materials) {
        if (mat.kind == MaterialKind::Baked)
            mark_baked(bounds_.grid, bricks_->baked_maxima()[b++], mat.style, m);
        if (mat.kind == MaterialKind::TransferFunction)
            mark_transfer(bounds_, mat.transfer_function, range_.lo, range_.width(),
                          mat.style.opacity, m);
    }
    const Material* live = scene_.live_material();
    if (live && weights_) mark_live(bounds_, scene_.spec, *weights_, live->style, m);
    return m;
}

// Per level-0 brick, the level a frame shows it at. At rest every brick is at full resolution.
// While the step is coarser than a voxel (the view moves, or new weights stream:
// interactive_step.h), a brick is shown at the level of that step, or coarser where one of its
// voxels covers less than a pixel.
std::vector<int> VolumeRenderer::brick_levels(const OrbitCamera& camera,
                                              const RenderSettings& rs) const {
    const BrickGrid& grid = bricks_->residency().grid();
    std::vector<int> levels(std::size_t(grid.brick_count()), 0);
    if (rs.step_voxels <= 1.0f) return levels;
    const int step_level = int(std::floor(std::log2(rs.step_voxels)));
    const Dims d = grid.dims();
    const glm::vec3 n(float(d.x), float(d.y), float(d.z));
    const float voxel = std::min({extent_.x / n.x, extent_.y / n.y, extent_.z / n.z});
    const float pixels_per_unit =
        float(context_.height()) / (2.0f * std::tan(glm::radians(camera.fov_deg) * 0.5f));
    const glm::vec3 eye = camera.eye();
    for (std::int64_t b = 0; b < grid.brick_count(); ++b) {
        const VoxelBox box = grid.box(grid.unlinear(b));
        const glm::vec3 centre(float(box.lo[0] + box.hi[0]) * 0.5f,
                               float(box.lo[1] + box.hi[1]) * 0.5f,
                               float(box.lo[2] + box.hi[2]) * 0.5f);
        const float distance = std::max(1e-3f, glm::length((centre / n - 0.5f) * extent_ - eye));
        const float pixels = voxel * pixels_per_unit / distance;  // one voxel's screen size
        const int footprint = pixels < 1.0f ? int(std::floor(-std::log2(pixels))) : 0;
        levels[std::size_t(b)] = std::max(step_level, footprint);
    }
    return levels;
}

void VolumeRenderer::set_eight_bit_taps(bool always) {
    eight_bit_taps_ = always;
    uploaded_volume_.reset();  // the next scene re-packs the taps
    if (has_layout_) apply_scene();
}

void VolumeRenderer::set_texture_budget(std::optional<double> mebibytes) {
    budget_ = texture_budget_of(gl_, mebibytes);
    if (has_layout_) apply_scene();
}

// The live shader path's textures (taps, and every frozen material in 16 bits) within budget.
// Streamed, the atlas holds what fits by construction (its bricks coarser where not).
bool VolumeRenderer::shader_path_fits() const {
    if (given_scene_.volume_level > 0) return true;
    return sixteen_bit_texture_bytes(ShaderLayout::of(given_scene_), baked_count(given_scene_),
                                     given_scene_.grid_dims()) <= budget_.bytes;
}

void VolumeRenderer::set_ramp_override(std::optional<OpacityRamp> ramp) {
    ramp_override_ = ramp;
    if (has_layout_) apply_scene();
}

void VolumeRenderer::set_live_path(LivePath path) {
    live_path_ = path;
    trial_.reset();
    if (path == LivePath::Auto) trial_.emplace();
    if (has_layout_) apply_scene();
}

LivePath VolumeRenderer::live_path() const {
    return trial_ ? trial_->current() : live_path_;
}

std::string VolumeRenderer::live_path_decision() const {
    return trial_ && trial_->decided() ? trial_->summary() : std::string();
}

// Baked only while there is room for one more baked material beside the frozen ones.
bool VolumeRenderer::baking_live() const {
    if (live_path() != LivePath::Bake || !given_scene_.live_material()) return false;
    return baked_count(given_scene_) < kMaxBaked;
}

void VolumeRenderer::set_scene(const RenderScene& scene) {
    scene.validate();
    const Dims d = scene.grid_dims();
    const bool brickable = brick_mode_ != BrickMode::Off && scene.volume->channels() == 1;
    if (std::max({d.x, d.y, d.z}) > texture_size_limit() && !brickable)
        throw std::invalid_argument("render scene: the volume is " + to_string(d) +
                                    ", this GL's 3-D textures hold at most " +
                                    std::to_string(texture_size_limit()) + " voxels per axis" +
                                    (scene.volume->channels() == 1
                                         ? " (--bricks auto or on renders it in bricks)"
                                         : " (a colour volume is not rendered in bricks)"));
    if (brick_mode_ == BrickMode::Off && scene.volume_level > 0)
        throw std::invalid_argument("render scene: --bricks off, but only level " +
                                    std::to_string(scene.volume_level) + " of " +
                                    scene.source->name() + " is held whole");
    if (brick_mode_ == BrickMode::On && scene.volume->channels() != 1)
        throw std::invalid_argument("render scene: --bricks on renders scalar volumes only");
    given_scene_ = scene;
    apply_scene();
}

void VolumeRenderer::apply_scene() {
    // Auto does not try a path whose textures would not fit: it is no choice there.
    if (trial_ && !trial_->decided() && given_scene_.live_material() && !shader_path_fits())
        trial_->settle(LivePath::Bake, "the shader path's textures exceed the texture budget (" +
                                           mebibytes(budget_.bytes) + ", " + budget_.source + ")");
    if (!baking_live()) return build_scene(given_scene_);
    const Material* live = given_scene_.live_material();
    if (!weights_ || weights_->material_id != live->id ||
        weights_->inputs != given_scene_.spec.input_count()) {
        live_bake_version_.reset();
        return build_scene(with_live_baked(given_scene_, nullptr));
    }
    // Auto counts all a new version costs: classifying, packing the texels, uploading.
    const bool new_version = live_bake_version_ != weights_->version;
    const auto start = std::chrono::steady_clock::now();
    build_scene(with_live_baked(given_scene_, std::make_shared<const WeightSet>(*weights_)));
    live_bake_version_ = weights_->version;
    if (trial_ && new_version) trial_->bake(milliseconds_since(start));
}

// The scene as the GPU gets it: given_scene_, validated in set_scene, or derived from it.
void VolumeRenderer::build_scene(const RenderScene& scene) {
    const int baked = baked_count(scene);
    if (baked > kMaxBaked)
        throw std::invalid_argument("render scene: more than " + std::to_string(kMaxBaked) +
                                    " frozen materials");
    ShaderLayout layout = ShaderLayout::of(scene);
    layout.bricked = wants_bricks(scene, layout);
    const bool new_layout = !has_layout_ || !(layout == layout_);
    const bool new_taps =
        new_layout && (layout.tap_needs().texture_count() != layout_.tap_needs().texture_count() ||
                       layout.bricked != layout_.bricked);
    const bool new_volume =
        scene.volume != uploaded_volume_ || new_taps ||
        (new_layout && layout.live_hidden > 0 && !colour_texture_ && scene.spec.channels == 3);
    scene_ = scene;
    if (ramp_override_)
        for (auto& m : scene_.materials) m.style.ramp = *ramp_override_;
    layout_ = layout;
    has_layout_ = true;
    baked_format_ = sixteen_bit_bytes(layout, baked, scene.grid_dims()) <= budget_.bytes
                        ? TexelFormat::Rgba16
                        : TexelFormat::Rgba8;
    if (new_volume) {
        upload_volume_textures();
        bounds_ = scene_.volume_level > 0
                      ? coarse_brick_bounds(*scene_.volume, scene_.volume_level, scene_.grid_dims())
                      : brick_bounds(*scene_.volume);
    }
    if (layout_.bricked)
        make_bricks(new_volume);
    else
        bricks_.reset();
    upload_baked_textures();
    for (const auto& m : scene_.materials)
        if (m.kind == MaterialKind::TransferFunction) upload_transfer_function(m);
    if (new_layout) build_program();
    gl_.UseProgram(program_.program.id());
    set_static_uniforms(program_);
    const Material* live = scene_.live_material();
    if (weights_ && live && weights_->material_id == live->id && weights_->hidden == live->hidden &&
        weights_->inputs == scene_.spec.input_count()) {
        if (new_layout) {
            upload_network(program_, *weights_);
            ++counters_.weight_uploads;
        }
    } else if (!baking_live()) {
        weights_.reset();
        weight_version_.reset();
    }
    update_static_occupancy();
    upload_occupancy(program_);
    debug_check_gl(gl_, "VolumeRenderer::set_scene");
}

void VolumeRenderer::choose_tap_format(const Volume& v) {
    // 8-bit stored voxels fit RGBA8 texels exactly, in half the memory of RGBA16, and on llvmpipe
    // (Mesa 22.3, 2 cores) the RGBA8 taps cost less: render bench band/live, 512^2, median CPU
    // ms per frame, RGBA16 -> RGBA8: Colin27 398 / 400 -> 342 / 330, the 256^3 phantom 357 / 353
    // -> 294 / 291 (two interleaved runs each, --eight-bit-taps). But llvmpipe filters unorm8
    // texels with 8-bit weights: between voxel centres the image is off the CPU reference by up
    // to 12-20 steps of 255, against 3 for RGBA16. So RGBA16 where it fits the budget, RGBA8
    // where memory is short (or set_eight_bit_taps asks).
    const std::optional<ValueRange> exact = exact_byte_range(v);
    const bool over_budget =
        sixteen_bit_texture_bytes(layout_, baked_count(scene_), scene_.grid_dims()) > budget_.bytes;
    tap_format_ =
        exact && (eight_bit_taps_ || over_budget) ? TexelFormat::Rgba8 : TexelFormat::Rgba16;
    tap_range_ = tap_format_ == TexelFormat::Rgba8 ? *exact
                 : scene_.volume_level > 0         ? streamed_tap_range(v, range_)
                                                   : range_;
}

void VolumeRenderer::upload_volume_textures() {
    const Volume& v = *scene_.volume;
    const auto [lo, hi] = v.value_range();
    range_ = {lo, hi};
    choose_tap_format(v);
    tap_textures_.clear();  // before the new ones are made: never two sets at once
    colour_texture_.reset();
    if (layout_.bricked) {
        // The atlas holds the volume's texels (make_bricks).
    } else if (v.channels() == 1) {
        for (int t = 0; t < layout_.tap_needs().texture_count(); ++t) {
            tap_textures_.push_back(allocate_3d(gl_, v.dims(), tap_format_));
            pack_scalar_taps(v, t, tap_range_, tap_format_,
                             slab_upload(gl_, tap_textures_.back(), v.dims(), tap_format_));
            ++counters_.texture_uploads;
        }
    } else if (layout_.live_hidden > 0) {
        colour_texture_ = allocate_3d(gl_, v.dims(), tap_format_);
        pack_colour(v, tap_range_, tap_format_,
                    slab_upload(gl_, colour_texture_, v.dims(), tap_format_));
        ++counters_.texture_uploads;
    }
    uploaded_volume_ = scene_.volume;
    const Dims d = scene_.grid_dims();
    const Spacing s = scene_.grid_spacing();
    const glm::vec3 mm(float(d.x) * s.x, float(d.y) * s.y, float(d.z) * s.z);
    extent_ = mm / std::max({mm.x, mm.y, mm.z});
}

bool VolumeRenderer::BakedTexture::made_from(const Material& m,
                                             const std::shared_ptr<const Volume>& v,
                                             TexelFormat f) const {
    const bool same_weights =
        weights == m.weights || (weights && m.weights && *weights == *m.weights);
    return volume == v && format == f && probability == m.probability && same_weights;
}

void VolumeRenderer::upload_baked_textures() {
    // A texture whose source is unchanged is kept: re-baking the live material each weight
    // version must not re-upload every frozen one.
    std::vector<BakedTexture> held = std::move(baked_);
    baked_.clear();
    if (layout_.bricked) return;  // baked per brick into the atlas (make_bricks)
    std::vector<const Material*> to_bake;
    for (const auto& m : scene_.materials) {
        if (m.kind != MaterialKind::Baked) continue;
        const auto it = std::find_if(held.begin(), held.end(), [&](const BakedTexture& t) {
            return t.texture && t.made_from(m, scene_.volume, baked_format_);
        });
        baked_.emplace_back();
        if (it != held.end()) {
            baked_.back() = std::move(*it);  // a texture moves once, even if two share a source
            held.erase(it);
        } else {
            to_bake.push_back(&m);
        }
    }
    // Textures no longer shown are refilled in place on the same grid: a new GL texture per
    // version is a fresh allocation the driver then faults in page by page. The rest go first,
    // so that no more than the scene's textures exist at once.
    std::erase_if(held, [&](const BakedTexture& t) {
        return t.volume != scene_.volume || t.format != baked_format_;
    });
    std::size_t next = 0;
    for (const Material* m : to_bake) {
        while (baked_[next].texture) ++next;
        GlTexture reuse;
        if (!held.empty()) {
            reuse = std::move(held.back().texture);
            held.pop_back();
        }
        BakedTexture& b = baked_[next];
        b.texture = bake_texture(*m, std::move(reuse), b.maxima);
        b.probability = m->probability;
        b.weights = m->weights;
        b.volume = scene_.volume;
        b.format = baked_format_;
        ++counters_.texture_uploads;
    }
}

// Bakes m slab by slab into `reuse` (or a new texture of the scene's grid).
GlTexture VolumeRenderer::bake_texture(const Material& m, GlTexture reuse, CellMaxima& maxima) {
    const Dims d = scene_.volume->dims();
    GlTexture t = reuse ? std::move(reuse) : allocate_3d(gl_, d, baked_format_);
    maxima = baked_texels_.pack(*scene_.volume, probability_planes(m, scene_), baked_format_,
                                slab_upload(gl_, t, d, baked_format_));
    return t;
}

void VolumeRenderer::update_static_occupancy() {
    static_mask_ = empty_mask();
    // Bricked, the baked materials are bounded through their networks: what to make resident
    // before anything is baked.
    if (layout_.bricked) bricks_->mark_baked_bounds(bounds_, static_mask_);
    std::size_t b = 0;
    for (const auto& m : scene_.materials) {
        if (m.kind == MaterialKind::Baked && !layout_.bricked)
            mark_baked(bounds_.grid, baked_[b++].maxima, m.style, static_mask_);
        if (m.kind == MaterialKind::TransferFunction)
            mark_transfer(bounds_, m.transfer_function, range_.lo, range_.width(), m.style.opacity,
                          static_mask_);
    }
}

// The occupied bricks as a bit mask and as the box the march is clipped to.
void VolumeRenderer::upload_occupancy(const VolumeProgram& p) {
    mask_ = static_mask_;
    const Material* live = scene_.live_material();
    if (live && weights_) mark_live(bounds_, scene_.spec, *weights_, live->style, mask_);
    if (layout_.bricked) {
        const std::size_t bricks = std::size_t(bricks_->residency().grid().brick_count());
        if (brick_levels_.size() != bricks) brick_levels_.assign(bricks, 0);
        const int before = bricks_->uploads();
        bricks_->make_resident(bounds_, mask_, brick_levels_);
        counters_.brick_uploads += bricks_->uploads() - before;
        mask_ = bricks_->shown_mask(bounds_, exact_baked_mask(), mask_);
    }
    const OccupancyGrid& g = bounds_.grid;
    glm::ivec3 lo(g.count), hi(-1);
    for (int z = 0; z < g.count.z; ++z)
        for (int y = 0; y < g.count.y; ++y)
            for (int x = 0; x < g.count.x; ++x) {
                const int i = g.index(x, y, z);
                if (!(mask_[std::size_t(i) / 32] >> (i % 32) & 1u)) continue;
                lo = glm::min(lo, glm::ivec3(x, y, z));
                hi = glm::max(hi, glm::ivec3(x, y, z));
            }
    const Dims d = scene_.grid_dims();
    const glm::vec3 n(float(d.x), float(d.y), float(d.z));
    if (hi.x < 0) {
        occupied_min_ = occupied_max_ = glm::vec3(0.0f);
    } else {
        occupied_min_ = (glm::vec3(lo * g.size) / n - 0.5f) * extent_;
        occupied_max_ = (glm::min(glm::vec3((hi + 1) * g.size), n) / n - 0.5f) * extent_;
    }
    gl_.UseProgram(p.program.id());
    p.components.march.set_occupancy(gl_, mask_, g, d);
}

void VolumeRenderer::upload_transfer_function(const Material& m) {
    std::vector<std::uint8_t> texels;
    for (const glm::vec4& c : m.transfer_function)
        for (int i = 0; i < 4; ++i)
            texels.push_back(std::uint8_t(std::lround(255.0f * std::clamp(c[i], 0.0f, 1.0f))));
    transfer_texture_ = make_texture(gl_);
    gl_.BindTexture(GL_TEXTURE_2D, transfer_texture_.id());
    set_volume_parameters(gl_, GL_TEXTURE_2D);
    gl_.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, GLsizei(m.transfer_function.size()), 1, 0, GL_RGBA,
                   GL_UNSIGNED_BYTE, texels.data());
    ++counters_.texture_uploads;
}

void VolumeRenderer::build_program() {
    fragment_source_ = generate_fragment_shader(layout_, ShaderMode::RayCast);
    program_ = link_volume_program(gl_, generate_vertex_shader(), fragment_source_);
    slice_program_.reset();
    ++counters_.program_builds;
}

void VolumeRenderer::set_static_uniforms(const VolumeProgram& p) const {
    const ShaderComponents& c = p.components;
    c.inputs.set(gl_, scene_.grid_dims(), scene_.grid_spacing(), tap_range_);
    c.baked.set_samplers(gl_, baked_count(scene_));
    c.transfer.set_sampler(gl_);
    if (layout_.bricked)
        c.pages.set(gl_, bricks_->residency().grid(), bricks_->residency().slots());
}

// Colour and opacity per material, the opacity corrected for a step of `ratio` voxels:
// 1 - (1 - opacity)^ratio, exact where the probability is 0 or 1.
void VolumeRenderer::set_material_uniforms(const VolumeProgram& p, float ratio) const {
    const ShaderComponents& c = p.components;
    int b = 0;
    for (const auto& m : scene_.materials) {
        const float opacity = 1.0f - std::pow(1.0f - std::min(m.style.opacity, 0.9999f), ratio);
        // The live material shows nothing until its first weights arrive.
        if (m.kind == MaterialKind::Live) c.live.set_style(gl_, m.style, weights_ ? opacity : 0.0f);
        if (m.kind == MaterialKind::Baked) c.baked.set_style(gl_, b++, m.style, opacity);
        if (m.kind == MaterialKind::TransferFunction) c.transfer.set_style(gl_, range_, opacity);
    }
}

void VolumeRenderer::upload_network(const VolumeProgram& p, const WeightSet& w) const {
    gl_.UseProgram(p.program.id());
    p.components.live.set_network(gl_, w);
}

bool VolumeRenderer::update_weights(const WeightSet& w) {
    const Material* live = given_scene_.live_material();
    if (!has_layout_ || !live || w.material_id != live->id) return false;
    if (weight_version_ == w.version && weights_) return false;
    if (!w.shape_ok() || w.inputs != scene_.spec.input_count())
        throw std::invalid_argument("weights of material " + std::to_string(w.material_id) +
                                    " version " + std::to_string(w.version) + " have " +
                                    std::to_string(w.inputs) + " inputs, the scene's spec has " +
                                    std::to_string(scene_.spec.input_count()));
    weights_ = w;
    weight_version_ = w.version;
    frames_since_new_weights_ = 0;
    if (trial_ && trial_->decided()) {  // weights streaming again: back to the measured path
        const LivePath before = trial_->current();
        trial_->weights_still_for(0);
        if (trial_->current() != before) {
            apply_scene();
            return true;
        }
    }
    if (baking_live()) {
        apply_scene();  // bakes this version: the network never reaches the shader
        ++counters_.weight_uploads;
        return true;
    }
    if (w.hidden != live->hidden) {
        // A new network shape is a new layout: regenerate the shader (set_scene uploads).
        for (auto& m : given_scene_.materials)
            if (m.kind == MaterialKind::Live) m.hidden = w.hidden;
        apply_scene();
        return true;
    }
    upload_network(program_, w);
    upload_occupancy(program_);
    slice_program_.reset();
    ++counters_.weight_uploads;
    debug_check_gl(gl_, "VolumeRenderer::update_weights");
    return true;
}

void VolumeRenderer::bind_textures() const {
    if (layout_.bricked) bricks_->bind(BakedMaterials::kFirstUnit, BrickPages::kUnit);
    for (std::size_t t = 0; t < tap_textures_.size(); ++t) {
        gl_.ActiveTexture(GL_TEXTURE0 + GLenum(t));
        gl_.BindTexture(GL_TEXTURE_3D, tap_textures_[t].id());
    }
    if (colour_texture_) {
        gl_.ActiveTexture(GL_TEXTURE0);
        gl_.BindTexture(GL_TEXTURE_3D, colour_texture_.id());
    }
    for (std::size_t b = 0; b < baked_.size(); ++b) {
        gl_.ActiveTexture(GL_TEXTURE0 + BakedMaterials::kFirstUnit + GLenum(b));
        gl_.BindTexture(GL_TEXTURE_3D, baked_[b].texture.id());
    }
    if (transfer_texture_) {
        gl_.ActiveTexture(GL_TEXTURE0 + TransferFunction::kUnit);
        gl_.BindTexture(GL_TEXTURE_2D, transfer_texture_.id());
    }
    gl_.ActiveTexture(GL_TEXTURE0);
}

void VolumeRenderer::set_frame_uniforms(const OrbitCamera& camera, const RenderSettings& rs) const {
    const MarchGeometry geometry{
        extent_,       occupied_min_, occupied_max_, scene_.grid_dims(), scene_.grid_spacing(),
        range_.width()};
    float ratio = std::clamp(rs.step_voxels, 0.05f, kMaxInteractiveStep);
    // Streamed, no sample needs to be finer than the finest level shown: while only coarse
    // bricks are there, the step is one of their voxels; while the view moves (a step over a
    // voxel), one of the next coarser level's, as the whole path's interactive step halves the
    // samples (a 2048^3 volume already shown at 4 voxels a sample: 8 while moving).
    if (layout_.bricked && scene_.volume_level > 0) {
        const int finest = bricks_->finest_shown() + (rs.step_voxels > 1.0f ? 1 : 0);
        ratio = std::max(ratio, float(1 << finest));
    }
    program_.components.march.set_frame(gl_, camera, rs, context_.width(), context_.height(),
                                        geometry, ratio);
    set_material_uniforms(program_, ratio);
}

void VolumeRenderer::render(const OrbitCamera& camera, const RenderSettings& settings) {
    if (!has_layout_) throw std::logic_error("VolumeRenderer::render before set_scene");
    frame_start_ = std::chrono::steady_clock::now();
    const int uploads_before = counters_.brick_uploads;
    gl_.BindFramebuffer(GL_FRAMEBUFFER, context_.framebuffer());
    gl_.Viewport(0, 0, context_.width(), context_.height());
    gl_.UseProgram(program_.program.id());
    gl_.BindVertexArray(vertex_array_.id());
    if (layout_.bricked) {
        std::vector<int> levels = brick_levels(camera, settings);
        if (levels != brick_levels_ || bricks_->news()) {
            brick_levels_ = std::move(levels);
            upload_occupancy(program_);
        }
    }
    bind_textures();
    set_frame_uniforms(camera, settings);
    if (settings.rows) {
        gl_.Enable(GL_SCISSOR_TEST);
        gl_.Scissor(0, settings.rows->begin, context_.width(),
                    std::max(0, settings.rows->end - settings.rows->begin));
    }
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
    if (settings.rows) gl_.Disable(GL_SCISSOR_TEST);
    ++counters_.frames;
    debug_check_gl(gl_, "VolumeRenderer::render");
    // A frame that filled atlas slots (bricks arriving, baked there) times the stream, not the
    // path: auto's trial waits for frames without.
    if (trial_ && !trial_->decided() && weights_ && counters_.brick_uploads == uploads_before)
        time_frame_for_trial();
    else if (trial_ && trial_->decided() && weights_)
        note_still_weights();
}

// Weights that stood still for a few frames may turn auto to the bake path (live_path.h).
void VolumeRenderer::note_still_weights() {
    const LivePath before = trial_->current();
    trial_->weights_still_for(++frames_since_new_weights_);
    if (trial_->current() != before) apply_scene();
}

// Auto's trial times whole frames (glFinish): only while it measures, a few frames at start.
void VolumeRenderer::time_frame_for_trial() {
    gl_.Finish();
    const LivePath before = trial_->current();
    trial_->frame(milliseconds_since(frame_start_));
    if (trial_->current() != before) apply_scene();
}

std::vector<std::uint8_t> VolumeRenderer::read_rgb() const {
    const int w = context_.width(), h = context_.height();
    std::vector<std::uint8_t> rgba(std::size_t(w) * h * 4), rgb(std::size_t(w) * h * 3);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, context_.framebuffer());
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl_.ReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
    for (int y = 0; y < h; ++y)  // GL rows are bottom-up
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 3; ++c)
                rgb[(std::size_t(h - 1 - y) * w + x) * 3 + c] =
                    rgba[(std::size_t(y) * w + x) * 4 + c];
    return rgb;
}

std::vector<float> VolumeRenderer::render_probability_slice(int z) {
    if (!weights_) throw std::logic_error("probability slice before any live weights");
    const Dims d = scene_.grid_dims();
    if (z < 0 || z >= d.z) throw std::out_of_range("probability slice z out of range");
    if (!slice_program_) build_slice_program();
    GlTexture target = make_texture(gl_);
    gl_.BindTexture(GL_TEXTURE_2D, target.id());
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl_.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl_.TexImage2D(GL_TEXTURE_2D, 0, GL_R32F, GLsizei(d.x), GLsizei(d.y), 0, GL_RED, GL_FLOAT,
                   nullptr);
    GlFramebuffer fbo = make_framebuffer(gl_);
    gl_.BindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    gl_.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target.id(), 0);
    if (gl_.CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("probability slice: float framebuffer incomplete");
    gl_.Viewport(0, 0, GLsizei(d.x), GLsizei(d.y));
    gl_.UseProgram(slice_program_->program.id());
    gl_.BindVertexArray(vertex_array_.id());
    bind_textures();
    gl_.Uniform1f(slice_program_->components.slice.location(), float(z));
    gl_.DrawArrays(GL_TRIANGLES, 0, 3);
    std::vector<float> out(std::size_t(d.x) * d.y);
    gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
    gl_.ReadPixels(0, 0, GLsizei(d.x), GLsizei(d.y), GL_RED, GL_FLOAT, out.data());
    gl_.BindFramebuffer(GL_FRAMEBUFFER, context_.framebuffer());
    debug_check_gl(gl_, "VolumeRenderer::render_probability_slice");
    return out;
}

void VolumeRenderer::build_slice_program() {
    slice_program_ =
        link_volume_program(gl_, generate_vertex_shader(),
                            generate_fragment_shader(layout_, ShaderMode::ProbabilitySlice));
    gl_.UseProgram(slice_program_->program.id());
    set_static_uniforms(*slice_program_);
    upload_network(*slice_program_, *weights_);
}

}  // namespace volpaint
