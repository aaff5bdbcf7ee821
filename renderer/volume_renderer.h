#pragma once
// The single-pass ray caster. set_scene uploads textures and builds the program for the scene's
// layout; update_weights uploads the live network's uniforms when (and only when) the version
// is new; render draws one frame into the context's framebuffer.
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "common/learning/weight_set.h"
#include "renderer/bricked_volume.h"
#include "renderer/components/shader_components.h"
#include "renderer/gl_context.h"
#include "renderer/gl_handle.h"
#include "renderer/live_path.h"
#include "renderer/occupancy.h"
#include "renderer/orbit_camera.h"
#include "renderer/render_scene.h"
#include "renderer/shader_generator.h"
#include "renderer/texture_budget.h"
#include "renderer/volume_textures.h"

namespace volpaint {

// A cutting plane in world coordinates: where dot(normal, x) > offset for every enabled plane,
// the volume is cut away (one plane: a half-space; two: a wedge, as in the paper's figure 11).
struct CutPlane {
    glm::vec3 normal{1, 0, 0};
    float offset = 0;
};

// Framebuffer rows [begin, end), bottom-up as GL counts them.
struct RowBand {
    int begin = 0, end = 0;
};

struct RenderSettings {
    float step_voxels = 1.0f;  // 1 or less at rest; up to 4 only while the camera moves
    bool jitter = true;
    glm::vec3 background{0.0f};
    std::vector<CutPlane> cuts;            // at most two
    glm::vec3 light{0.35f, 0.65f, 0.25f};  // ambient, diffuse, specular
    bool skip_empty = true;  // jump over bricks where nothing can show (see occupancy.h)
    // Set: only these rows are drawn and the others keep their pixels, so that a frame too slow
    // for one call is drawn band by band over several (the trainer's 3-D pane on a slow GL).
    std::optional<RowBand> rows{};
};

// What the renderer did to GL, so tests can assert that an unchanged frame did nothing more.
struct RenderCounters {
    int program_builds = 0;
    int texture_uploads = 0;
    int brick_uploads = 0;  // atlas slots filled (the bricked path)
    int weight_uploads = 0;
    int frames = 0;
};

class VolumeRenderer {
  public:
    explicit VolumeRenderer(GlContext& context);

    // Throws std::invalid_argument (scene) or std::runtime_error (GLSL) naming the reason.
    void set_scene(const RenderScene& scene);
    // Whole textures or bricks (renderer/bricked_volume.h); default Auto.
    void set_brick_mode(BrickMode mode);
    // The widest 3-D texture to make: GL_MAX_3D_TEXTURE_SIZE, or less (null: the driver's).
    void set_texture_size_limit(std::optional<int> texels);
    bool bricked() const { return has_layout_ && layout_.bricked; }
    // The widest 3-D texture made: GL_MAX_3D_TEXTURE_SIZE or the limit set above.
    int texture_size_limit() const;
    // The bricked path's atlas and page table while the scene is bricked, else null.
    const BrickedVolume* bricks() const { return bricked() ? bricks_.get() : nullptr; }
    // Texture memory scenes may take (renderer/texture_budget.h); null: what the driver says.
    void set_texture_budget(std::optional<double> mebibytes);
    const TextureBudget& texture_budget() const { return budget_; }
    // True: 8-bit stored volumes take RGBA8 taps and colour texels (the stored bytes exactly, in
    // half the texture memory) even where RGBA16 fits the budget; default false (see
    // choose_tap_format).
    void set_eight_bit_taps(bool always);
    TexelFormat tap_format() const { return tap_format_; }
    // Set: every material of every scene uses this opacity ramp instead of its own (--ramp).
    void set_ramp_override(std::optional<OpacityRamp> ramp);
    // Where the live network runs (renderer/live_path.h); Auto measures both on the first
    // frames that show it. Default: Shader.
    void set_live_path(LivePath path);
    LivePath live_path() const;  // Shader or Bake: what frames use now
    // Once Auto has decided: its choice and the figures behind it; otherwise "".
    std::string live_path_decision() const;
    // Uploads the live material's network if this is its newest version; true when it did.
    // Weights for other materials are ignored. Throws when the shape does not fit the scene.
    bool update_weights(const WeightSet& weights);
    void render(const OrbitCamera& camera, const RenderSettings& settings);
    // The framebuffer as RGB8, rows top-down.
    std::vector<std::uint8_t> read_rgb() const;
    // Live probability at the voxel centres of slice z through the same generated network code.
    std::vector<float> render_probability_slice(int z);

    bool has_scene() const { return has_layout_; }
    // GL_MAX_FRAGMENT_UNIFORM_VECTORS of this context: what bounds a live network's size.
    int fragment_uniform_vectors() const { return fragment_uniform_vectors_; }
    const RenderCounters& counters() const { return counters_; }
    // The occupancy bits the march skips by (occupancy.h): what the last frame could show.
    const OccupancyMask& occupancy() const { return mask_; }
    const std::string& fragment_source() const { return fragment_source_; }
    std::optional<std::uint64_t> weight_version() const { return weight_version_; }

  private:
    int fragment_uniform_vectors_ = 0;
    int max_3d_texture_size_ = 0;
    std::optional<OpacityRamp> ramp_override_;
    // The live path: the scene as given, and the bake of the live network on the bake path.
    LivePath live_path_ = LivePath::Shader;
    std::optional<LivePathTrial> trial_;
    int frames_since_new_weights_ = 0;  // frames drawn since the live weights last changed
    RenderScene given_scene_;
    std::optional<std::uint64_t> live_bake_version_;
    std::chrono::steady_clock::time_point frame_start_;
    bool baking_live() const;
    void apply_scene();
    void build_scene(const RenderScene& scene);
    void time_frame_for_trial();
    void note_still_weights();
    bool shader_path_fits() const;
    void upload_volume_textures();
    // RGBA8 or RGBA16 taps and colour texels for `v`, and the range they span.
    void choose_tap_format(const Volume& v);
    void upload_baked_textures();
    GlTexture bake_texture(const Material& m, GlTexture reuse, CellMaxima& maxima);
    void upload_transfer_function(const Material& m);
    void build_program();
    void build_slice_program();
    void set_static_uniforms(const VolumeProgram& program) const;
    void set_material_uniforms(const VolumeProgram& program, float step_ratio) const;
    void upload_network(const VolumeProgram& program, const WeightSet& w) const;
    void set_frame_uniforms(const OrbitCamera& camera, const RenderSettings& settings) const;
    void bind_textures() const;
    void update_static_occupancy();
    bool wants_bricks(const RenderScene& scene, const ShaderLayout& layout) const;
    void make_bricks(bool new_volume);
    OccupancyMask exact_baked_mask() const;
    std::vector<int> brick_levels(const OrbitCamera& camera, const RenderSettings& settings) const;
    void upload_occupancy(const VolumeProgram& program);

    GlContext& context_;
    const GlFunctions& gl_;
    GlVertexArray vertex_array_;
    RenderScene scene_;
    ShaderLayout layout_;
    bool has_layout_ = false;
    std::string fragment_source_;
    VolumeProgram program_;
    std::optional<VolumeProgram> slice_program_;  // made on first use, dropped on any change
    std::shared_ptr<const Volume> uploaded_volume_;
    std::vector<GlTexture> tap_textures_;
    GlTexture colour_texture_;
    // A baked material's texture, with what it was made from: a frozen material's texture is
    // kept while its source is unchanged, and the live bake's is refilled in place.
    struct BakedTexture {
        std::shared_ptr<const std::vector<float>> probability;
        std::shared_ptr<const WeightSet> weights;
        std::shared_ptr<const Volume> volume;
        TexelFormat format = TexelFormat::Rgba16;
        GlTexture texture;
        CellMaxima maxima;
        bool made_from(const Material& m, const std::shared_ptr<const Volume>& v,
                       TexelFormat f) const;
    };
    std::vector<BakedTexture> baked_;
    TexelFormat baked_format_ = TexelFormat::Rgba16;
    BakedTexels baked_texels_;  // buffers kept: the live bake re-packs at each version
    TextureBudget budget_;
    GlTexture transfer_texture_;
    ValueRange range_;      // the volume's values: transfer functions, gradient shading
    ValueRange tap_range_;  // what the tap and colour texels span: range_, or exact_byte_range
    TexelFormat tap_format_ = TexelFormat::Rgba16;
    bool eight_bit_taps_ = false;
    glm::vec3 occupied_min_{-0.5f}, occupied_max_{0.5f};  // world box of the occupied bricks
    glm::vec3 extent_{1.0f};                              // world size of the whole volume
    BrickBounds bounds_;
    BrickMode brick_mode_ = BrickMode::Auto;
    std::optional<int> texture_size_limit_;
    std::unique_ptr<BrickedVolume> bricks_;
    std::vector<int> brick_levels_;  // per level-0 brick, the level frames ask for
    OccupancyMask static_mask_;      // frozen and transfer-function materials
    OccupancyMask mask_;             // static_mask_ | the live network's bricks
    std::optional<WeightSet> weights_;
    std::optional<std::uint64_t> weight_version_;
    RenderCounters counters_;
};

}  // namespace volpaint
