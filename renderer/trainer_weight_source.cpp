#include "renderer/trainer_weight_source.h"

#include <algorithm>
#include <utility>

#include "common/volume/volume_hash.h"
#include "common/volume/volume_io.h"
#include "renderer/components/baked_materials.h"
#include "renderer/scene_builder.h"
#include "renderer/shader_generator.h"

namespace volpaint {

namespace {
protocol::ClientOptions with_renderer_limits(protocol::ClientOptions o) {
    if (o.limits.max_baked == 0) o.limits.max_baked = kMaxBaked;
    if (o.limits.max_volume_bytes == 0) o.limits.max_volume_bytes = default_memory_limit();
    return o;
}
}  // namespace

TrainerWeightSource::TrainerWeightSource(protocol::ClientOptions options,
                                         std::shared_ptr<const Volume> local)
    : options_(with_renderer_limits(options)),
      client_(options_),
      server_(options.server.to_string()),
      local_(std::move(local)),
      failures_("trainer " + server_) {
    if (local_) local_hash_ = volume_hash(*local_);
}

std::vector<WeightSet> TrainerWeightSource::poll() {
    client_.poll();
    if (client_.take_scene_change()) scene_pending_ = true;
    if (client_.take_weights_changed() && frozen_weights_changed()) scene_pending_ = true;
    // Between a SCENE with a new spec and the WEIGHTS for it, the old weights do not fit the
    // new shader: hand out only those that do.
    // A live network grown past what the shader holds is baked instead: rebuild the scene.
    std::vector<WeightSet> fitting = client_.weights();
    if (client_.scene()) {
        const int inputs = client_.scene()->spec.input_count();
        const int limit = live_hidden_limit();
        std::erase_if(fitting, [&](const WeightSet& w) {
            const bool too_big = limit > 0 && w.hidden > limit;
            if (too_big && !baked_versions_.contains(w.material_id)) scene_pending_ = true;
            return w.inputs != inputs || too_big;
        });
    }
    return fitting;
}

bool TrainerWeightSource::frozen_weights_changed() const {
    for (const auto& [id, version] : baked_versions_) {
        const WeightSet* w = client_.weights_for(id);
        if (w && w->version != version) return true;
    }
    return false;
}

void TrainerWeightSource::set_brick_rule(BrickMode mode, std::size_t texture_budget,
                                         int max_texture_size, std::size_t first_frame_bytes) {
    brick_mode_ = mode;
    first_frame_bytes_ = first_frame_bytes;
    texture_budget_ = texture_budget;
    max_texture_size_ = max_texture_size;
}

bool TrainerWeightSource::streams(const protocol::Scene& scene) const {
    if (brick_mode_ == BrickMode::Off || (local_ && local_hash_ == scene.volume.hash)) return false;
    const protocol::SourceDescription* s = client_.source();
    if (!s || s->empty() || s->id != scene.volume.hash || s->layout.channels != 1) return false;
    if (!coarse_level(s->layout, first_frame_bytes_)) return false;
    if (brick_mode_ == BrickMode::On) return true;
    const Dims d = scene.volume.dims;
    const std::size_t voxels = std::size_t(d.count());
    return scene.volume.voxel_bytes() > options_.limits.max_volume_bytes ||
           (texture_budget_ > 0 && voxels * 8 > texture_budget_) ||
           (max_texture_size_ > 0 && std::max({d.x, d.y, d.z}) > max_texture_size_);
}

// The coarse level as the scene's volume, the source behind it; null until the level is held.
std::shared_ptr<const RenderScene> TrainerWeightSource::streamed_scene(
    const protocol::Scene& scene) {
    if (!remote_ || (remote_->id() != 0 && remote_->id() != scene.volume.hash))
        // The bricks held within the memory a whole volume may take (--memory-budget).
        remote_ = std::make_unique<RemoteVolume>(options_, first_frame_bytes_,
                                                 options_.limits.max_volume_bytes);
    if (!remote_->ready()) return nullptr;
    scene_pending_ = false;
    auto out = std::make_shared<RenderScene>(build_scene(scene, remote_->coarse_volume()));
    out->source = remote_->source();
    out->volume_level = remote_->level();
    note_ = "trainer " + server_ + ": " + remote_->summary();
    return out;
}

std::shared_ptr<const Volume> TrainerWeightSource::volume_for(const protocol::Scene& scene) {
    if (local_ && local_hash_ == scene.volume.hash) return local_;
    client_.fetch_volume();
    auto fetched = client_.fetched_volume();
    if (!fetched) return nullptr;
    if (fetched != checked_fetch_) {
        if (volume_hash(*fetched) != scene.volume.hash) return nullptr;  // still the old one
        checked_fetch_ = fetched;
    }
    return fetched;
}

int TrainerWeightSource::live_hidden_limit() const {
    if (uniform_vectors_ <= 0 || !client_.scene()) return 0;
    return max_live_hidden(uniform_vectors_, client_.scene()->spec.input_count());
}

void TrainerWeightSource::note_degraded_live(const protocol::Scene& scene) {
    const int limit = live_hidden_limit();
    for (const auto& m : scene.materials) {
        const WeightSet* w = client_.weights_for(m.id);
        const int hidden = std::max(m.hidden, w ? w->hidden : 0);
        if (!m.frozen && limit > 0 && hidden > limit)
            note_ = "trainer " + server_ + ": material " + std::to_string(m.id) + " has " +
                    std::to_string(hidden) + " hidden units, this GPU's fragment shader holds " +
                    std::to_string(limit) + "; baked on the CPU instead of live";
    }
}

RenderScene TrainerWeightSource::build_scene(const protocol::Scene& scene,
                                             std::shared_ptr<const Volume> volume) {
    note_degraded_live(scene);
    RenderScene out =
        build_render_scene(scene, std::move(volume), client_.weights(), live_hidden_limit());
    baked_versions_.clear();
    for (const Material& m : out.materials)
        if (m.kind == MaterialKind::Baked)
            baked_versions_[m.id] = client_.weights_for(m.id)->version;
    return out;
}

std::shared_ptr<const RenderScene> TrainerWeightSource::poll_scene() {
    if (!scene_pending_ || !client_.scene()) return nullptr;
    if (streams(*client_.scene())) return streamed_scene(*client_.scene());
    auto volume = volume_for(*client_.scene());
    if (!volume) return nullptr;  // fetching: keep showing the last scene
    scene_pending_ = false;
    return std::make_shared<RenderScene>(build_scene(*client_.scene(), std::move(volume)));
}

std::string TrainerWeightSource::take_event() {
    if (!note_.empty()) return std::exchange(note_, {});
    const auto& c = client_.counters();
    if (c.good_connects != good_seen_) {
        good_seen_ = c.good_connects;
        failures_.recovered();
    }
    const auto now = FailureReport::Clock::now();
    const std::uint64_t errors = c.disconnects + c.errors;
    if (errors == errors_seen_ || client_.last_error().empty()) return failures_.due(now);
    errors_seen_ = errors;
    return failures_.failed(client_.last_error(), now);
}

std::string TrainerWeightSource::failure() const {
    const auto& scene = client_.scene();
    if (!scene || (local_ && local_hash_ == scene->volume.hash)) return {};
    if (streams(*scene))
        return remote_ && !remote_->failure().empty()
                   ? "trainer " + server_ + ": " + remote_->failure()
                   : std::string();
    const auto& fetch = client_.volume_progress();
    if (fetch.state != protocol::FetchState::Failed) return {};
    return "trainer " + server_ + ": volume fetch failed: " + fetch.error;
}

// What the next poll_scene() will block on, said one frame ahead so the window shows it while
// the work runs ("" when no scene is about to be built).
std::string TrainerWeightSource::preparing() const {
    if (!scene_pending_ || !client_.scene()) return {};
    const protocol::Scene& scene = *client_.scene();
    const bool have_volume = (local_ && local_hash_ == scene.volume.hash) ||
                             client_.fetched_volume() != nullptr ||
                             (remote_ && remote_->coarse_volume() && streams(scene));
    if (!have_volume) return {};
    const int baked = protocol::baked_material_count(scene);
    if (baked == 0) return "building the scene";
    return "baking " + std::to_string(baked) + (baked == 1 ? " material" : " materials");
}

std::string TrainerWeightSource::state() const {
    std::string s = protocol::to_string(client_.state()) + " " + server_;
    const auto& fetch = client_.volume_progress();
    if (remote_ && client_.scene() && streams(*client_.scene()))
        s += ", " + remote_->progress();
    else if (fetch.state == protocol::FetchState::Failed)
        s += ", volume fetch failed: " + fetch.error;
    else if (fetch.total && fetch.received < fetch.total)
        s += ", volume " + std::to_string(int(100 * fetch.fraction())) + "%";
    if (const std::string next = preparing(); !next.empty()) s += ", " + next;
    if (client_.state() == protocol::ClientState::Reconnecting && !client_.last_error().empty())
        s += " (" + client_.last_error() + ")";
    return s;
}

}  // namespace volpaint
