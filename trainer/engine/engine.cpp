#include "trainer/engine/engine.h"

#include <set>
#include <stdexcept>
#include <thread>
#include <tuple>

#include "common/classify/classify.h"
#include "common/classify/slice_geometry.h"
#include "common/features/features.h"
#include "common/paint/paint_limits.h"
#include "common/volume/display_window.h"
#include "trainer/engine/slice_plane.h"

namespace volpaint {

namespace {
PaintedMaterial untrained_material(std::uint32_t id, MaterialStyle style, Dims dims) {
    PaintedMaterial m;
    m.id = id;
    m.style = std::move(style);
    m.paint = PaintLayer(dims);
    return m;
}
}  // namespace

void Engine::check_fits_volume(const FeatureSpec& spec) const {
    spec.validate();
    if (spec.channels != volume_.channels())
        throw std::invalid_argument("engine: feature spec has " + std::to_string(spec.channels) +
                                    " channel(s), the volume " +
                                    std::to_string(volume_.channels()));
}

// Where the volume is read in pieces, the statistics that need all of it (the grey window,
// normalisation, the background prior's pool) come from its overview: a coarser level of the same
// voxels, whose value statistics match level 0's but for the smoothing. Training and every
// classifier use the one normalisation they get, so results agree with each other.
Engine::Engine(EngineVolume volume, FeatureSpec spec, TrainingOptions options)
    : volume_(std::move(volume)), spec_(spec), options_(options) {
    const DisplayWindow window = initial_window(volume_.overview());
    display_range_ = {window.lo, window.hi};
    check_fits_volume(spec_);
    normalisation_ = normalisation_from_volume(volume_.overview(), spec_);
    MaterialStyle first;
    first.colour = material_palette().front();
    materials_.push_back(untrained_material(0, std::move(first), volume_.dims()));
    restart_loop();
}

Engine::~Engine() = default;

void Engine::restart_loop(const WeightSet* start_from) {
    loop_.reset();  // joins the old worker before a new one starts
    seen_snapshot_.reset();
    loop_ = std::make_unique<TrainingLoop>(
        spec_, normalisation_, options_, live().id,
        std::chrono::milliseconds(20),  // a stroke reaches renderers in ~a frame
        start_from);
    samples_ = volume_.held() ? PaintSamples(volume_.volume(), spec_)
                              : PaintSamples(volume_.painted_source(), spec_);
    samples_.rebuild(live().paint);
    prior_ = BackgroundPrior(volume_.overview(), spec_, options_.background_prior_margin,
                             options_.background_prior_share);
    samples_changed_ = true;
    hand_over_samples();
    if (training_) loop_->resume();
}

void Engine::hand_over_samples() {
    if (!samples_changed_) return;
    // Moved, not copied, from here to the trainer: each copy of the rows is the bulk of a
    // sample's cost (samples_bytes_per_voxel, scripts/bench.sh samples).
    SampleSet samples = samples_.samples(prior_.max_added());
    const std::size_t painted = samples.size();
    samples = prior_.with_prior(std::move(samples));
    prior_samples_ = samples.size() - painted;
    loop_->set_samples(std::move(samples));
    samples_changed_ = false;
}

TrainingStatus Engine::status() {
    hand_over_samples();
    return loop_->status();
}

std::string Engine::cannot_add_material() const {
    return materials_.size() < kMaxMaterials ? "" : material_limit_reason();
}

void Engine::add_material(MaterialStyle style) {
    if (const std::string why = cannot_add_material(); !why.empty())
        throw std::invalid_argument("engine: cannot add material '" + style.name + "': " + why);
    loop_->pause();
    refresh_weights();
    PaintedMaterial& old = materials_.back();
    old.frozen = true;
    old.history.freeze();
    const std::uint32_t id = old.id + 1;
    materials_.push_back(untrained_material(id, std::move(style), volume_.dims()));
    restart_loop();
}

std::vector<Rgb> Engine::colours() const {
    std::vector<Rgb> out;
    for (const PaintedMaterial& m : materials_) out.push_back(m.style.colour);
    return out;
}

void Engine::set_style(std::size_t material, MaterialStyle style) {
    materials_.at(material).style = std::move(style);
}

void Engine::paint(std::span<const Stroke> strokes, bool continue_action) {
    if (strokes.empty()) return;
    for (const Stroke& s : strokes)  // before any change: a refused action leaves no trace
        if (const std::string why = stroke_problem(s, volume_.dims()); !why.empty())
            throw std::invalid_argument("engine: stroke refused: " + why);
    if (const std::string why = over_limits(strokes); !why.empty())
        throw std::invalid_argument("engine: stroke refused: " + why);
    PaintedMaterial& m = materials_.back();
    samples_.update(m.paint, m.history.paint(m.paint, strokes, continue_action));
    samples_changed_ = true;
}

std::string Engine::over_limits(std::span<const Stroke> strokes) const {
    std::size_t held = 0;
    for (const PaintedMaterial& m : materials_) held += m.strokes().size();
    if (held + strokes.size() > kMaxStrokes)
        return "the session holds " + std::to_string(held) + " strokes, at most " +
               std::to_string(kMaxStrokes) + " fit one";
    // An upper bound (overlapping strokes count twice), so the test costs one pass per stroke.
    auto painted = std::int64_t(samples_.size());
    for (const Stroke& s : strokes)
        if (s.paint != Paint::None) painted += live().paint.unpainted(s);
    if (const std::string why = painted_voxels_problem(painted); !why.empty())
        return "the live material would hold up to " + why +
               " (erase some, or paint a smaller region)";
    return "";
}

std::size_t Engine::paint_new(std::span<const Stroke> strokes) {
    using Key = std::tuple<int, std::array<std::int64_t, 3>, double, Paint>;
    const auto key = [](const Stroke& s) { return Key{s.axis, s.center, s.radius, s.paint}; };
    std::set<Key> held;
    for (const Stroke& s : live().strokes()) held.insert(key(s));
    std::size_t skipped = 0;
    for (const Stroke& s : strokes) {
        if (!held.insert(key(s)).second) {
            ++skipped;
            continue;
        }
        paint(s);
    }
    return skipped;
}

bool Engine::undo() {
    PaintedMaterial& m = materials_.back();
    return resample(m.history.undo(m.paint));
}

bool Engine::redo() {
    PaintedMaterial& m = materials_.back();
    return resample(m.history.redo(m.paint));
}

bool Engine::resample(std::optional<std::span<const VoxelChange>> changes) {
    if (!changes) return false;
    samples_.update(materials_.back().paint, *changes);
    samples_changed_ = true;
    return true;
}

void Engine::set_spec(FeatureSpec spec) {
    check_fits_volume(spec);
    if (spec == spec_) return;
    if (materials_.size() > 1)
        throw std::invalid_argument(
            "engine: the feature spec is shared by all materials; change it before adding a "
            "second");
    spec_ = spec;
    normalisation_ = normalisation_from_volume(volume_.overview(), spec_);
    materials_.back().weights.reset();
    restart_loop();
}

void Engine::set_hidden(int hidden) {
    if (hidden < 1 || hidden > 64)
        throw std::invalid_argument("engine: hidden units must be 1..64");
    if (hidden == options_.hidden) return;
    options_.hidden = hidden;
    materials_.back().weights.reset();
    restart_loop();
}

void Engine::set_background_prior(bool on) {
    if (on == background_prior()) return;
    options_.background_prior_margin = on ? TrainingOptions{}.background_prior_margin : -1.0f;
    if (on && options_.background_prior_share <= 0)
        options_.background_prior_share = TrainingOptions{}.background_prior_share;
    prior_ = BackgroundPrior(volume_.overview(), spec_, options_.background_prior_margin,
                             options_.background_prior_share);
    samples_changed_ = true;
    hand_over_samples();
}

void Engine::start_training() {
    hand_over_samples();
    training_ = true;
    loop_->resume();
}

void Engine::pause_training() {
    hand_over_samples();  // so that the paused loop holds every stroke painted
    training_ = false;
    loop_->pause();
}

bool Engine::refresh_weights() {
    hand_over_samples();
    auto snapshot = loop_->latest();
    if (!snapshot || snapshot == seen_snapshot_) return false;
    seen_snapshot_ = snapshot;
    auto stamped = std::make_shared<WeightSet>(*snapshot);
    stamped->material_id = live().id;
    stamped->version = ++version_;
    materials_.back().weights = std::move(stamped);
    return true;
}

std::vector<WeightSet> Engine::weights() const {
    std::vector<WeightSet> out;
    for (const PaintedMaterial& m : materials_)
        if (m.weights) out.push_back(*m.weights);
    return out;
}

bool Engine::wait_for_new_weights(std::uint64_t version, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        refresh_weights();
        if (version_ > version) return true;
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return false;
}

Session Engine::to_session(const std::string& volume_path, const std::string& volume_hash) const {
    Session s;
    s.volume_path = volume_path;
    s.volume_hash = volume_hash;
    s.dims = volume_.dims();
    s.channels = volume_.channels();
    s.spec = spec_;
    s.training = options_;
    s.version = version_;
    for (const PaintedMaterial& m : materials_) {
        SessionMaterial sm{.id = m.id,
                           .style = m.style,
                           .frozen = m.frozen,
                           .strokes = m.history.strokes(),
                           .action_ends = m.history.action_ends(),
                           .weights = std::nullopt};
        if (m.weights) sm.weights = *m.weights;
        s.materials.push_back(std::move(sm));
    }
    return s;
}

std::unique_ptr<Engine> Engine::restore(EngineVolume volume, const Session& session) {
    if (volume.dims() != session.dims || volume.channels() != session.channels)
        throw SessionError("session was painted on a volume of " + to_string(session.dims) +
                           " voxels and " + std::to_string(session.channels) +
                           " channel(s), this one has " + to_string(volume.dims()) + " and " +
                           std::to_string(volume.channels()));
    auto engine = std::make_unique<Engine>(std::move(volume), session.spec, session.training);
    engine->loop_.reset();
    engine->materials_.clear();
    for (const SessionMaterial& sm : session.materials) {
        PaintedMaterial m = untrained_material(sm.id, sm.style, engine->volume_.dims());
        m.frozen = sm.frozen;
        for (const Stroke& s : sm.strokes)
            if (const std::string why = stroke_problem(s, session.dims); !why.empty())
                throw SessionError("session stroke of material '" + sm.style.name +
                                   "' refused: " + why);
        // The live material's samples, bounded as paint() bounds them, before its history
        // (which records every changed voxel) and its samples are built.
        if (&sm == &session.materials.back())
            if (const std::string why =
                    painted_voxels_problem(painted_voxel_count(sm.strokes, session.dims));
                !why.empty())
                throw SessionError("session material '" + sm.style.name + "' has " + why);
        m.history = PaintHistory(sm.strokes, sm.action_ends, m.paint);
        if (sm.weights) {
            if (sm.weights->inputs != session.spec.input_count() || !sm.weights->shape_ok())
                throw SessionError("session weights of material '" + sm.style.name +
                                   "' do not fit its feature spec");
            m.weights = std::make_shared<const WeightSet>(*sm.weights);
        }
        engine->materials_.push_back(std::move(m));
    }
    engine->version_ = session.version;
    // Training resumes from the saved weights; until it runs, they stand unchanged.
    auto kept = engine->materials_.back().weights;
    engine->restart_loop(kept.get());
    engine->materials_.back().weights = kept;
    return engine;
}

bool Engine::classify_slice(std::size_t material, int axis, std::int64_t index,
                            std::span<float> out) const {
    if (!materials_.at(material).weights) return false;
    return classify_plane(material, full_plane(volume_, axis, index, voxel_reach(spec_.inputs())),
                          out);
}

bool Engine::classify_plane(std::size_t material, const SlicePlane& plane,
                            std::span<float> out) const {
    const auto& w = materials_.at(material).weights;
    if (!w) return false;
    classify_picture(plane, spec_, *w, out);
    return true;
}

std::vector<float> Engine::classify_volume(std::size_t material) const {
    const auto& w = materials_.at(material).weights;
    if (!w)
        throw std::logic_error("engine: material '" + materials_.at(material).style.name +
                               "' has no weights yet");
    const Volume& v = volume_.volume();
    std::vector<float> p(static_cast<std::size_t>(v.dims().count()));
    volpaint::classify_volume(v, spec_, *w, p);
    return p;
}

}  // namespace volpaint
