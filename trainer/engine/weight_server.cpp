#include "trainer/engine/weight_server.h"

#include <cstdio>

#include "common/volume/memory_pyramid.h"
#include "common/volume/volume_hash.h"
#include "trainer/engine/engine.h"
#include "trainer/engine/engine_scene.h"

namespace volpaint {

WeightServer::WeightServer(const Engine& engine, protocol::ServerOptions options,
                           std::uint64_t pyramid_above)
    : pyramid_above_(pyramid_above),
      server_(std::make_unique<protocol::Server>(std::move(options))) {
    update_scene(engine);
    publish(engine);
}

void WeightServer::update_scene(const Engine& engine) {
    if (engine.voxels().shared_source() != served_) {  // hashed once per volume, not per scene
        served_ = engine.voxels().shared_source();
        serve_voxels(engine.voxels());
    }
    protocol::Scene next = engine_scene(engine, volume_);
    next.version = scene_.version;
    if (scene_.version != 0 && next == scene_) return;
    next.version = scene_.version + 1;
    scene_ = next;
    server_->set_scene(scene_);
}

// A volume held whole is fetched whole by renderers that fit it (and brick by brick by those
// that do not); one read in pieces is served brick by brick only, from its pyramid, so a
// renderer starts from the coarsest level and never asks for all of it at once.
void WeightServer::serve_voxels(const EngineVolume& voxels) {
    if (voxels.held()) {
        volume_ = protocol::identify_volume(voxels.volume());
        server_->set_volume(voxels.shared_volume());
        if (voxels.volume().memory_bytes() > pyramid_above_)
            server_->set_source(std::make_shared<MemoryPyramid>(voxels.shared_volume()),
                                volume_.hash);
        return;
    }
    const SourceLayout& l = voxels.source().layout();
    volume_ = {.dims = l.dims(),
               .spacing = l.spacing,
               .channels = l.channels,
               .datatype = to_string(l.type),
               .hash = parse_volume_hash(source_hash(voxels))};
    server_->set_volume(nullptr);
    server_->set_source(voxels.shared_source(), volume_.hash);
}

void WeightServer::publish(const Engine& engine) {
    update_scene(engine);  // a retrained material may have a new shape
    auto sets = engine.weights();
    if (sets.empty()) return;
    try {
        server_->publish(std::move(sets));
    } catch (const std::invalid_argument& e) {
        // Training restores the last good weights on divergence, so a bad set is a bug worth a
        // line, never a reason to stop serving the good ones already out.
        std::fprintf(stderr, "volpaint-trainer: weights not published: %s\n", e.what());
    }
}

std::string WeightServer::status() const {
    const protocol::ServerStats s = server_->stats();
    char line[256];
    std::snprintf(line, sizeof line, "%s%s\n%llu renderer(s) connected, %llu weight frames sent",
                  server_->listen_address().c_str(),
                  server_->token_required() ? " (token required)" : "",
                  static_cast<unsigned long long>(s.clients),
                  static_cast<unsigned long long>(s.weights_sent));
    return line;
}

}  // namespace volpaint
