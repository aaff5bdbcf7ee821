#include "trainer/engine/weight_server.h"

#include <cstdio>

#include "trainer/engine/engine.h"
#include "trainer/engine/engine_scene.h"

namespace volpaint {

WeightServer::WeightServer(const Engine& engine, protocol::ServerOptions options)
    : server_(std::make_unique<protocol::Server>(std::move(options))) {
    update_scene(engine);
    publish(engine);
}

void WeightServer::update_scene(const Engine& engine) {
    if (engine.shared_volume() != served_) {  // hashed once per volume, not per scene
        served_ = engine.shared_volume();
        volume_ = protocol::identify_volume(*served_);
        server_->set_volume(served_);
    }
    protocol::Scene next = engine_scene(engine, volume_);
    next.version = scene_.version;
    if (scene_.version != 0 && next == scene_) return;
    next.version = scene_.version + 1;
    scene_ = next;
    server_->set_scene(scene_);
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
