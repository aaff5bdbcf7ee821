#pragma once
// The trainer's end of the wire: keeps the protocol server's scene and weights in step with the
// engine. The server runs on its own thread; everything here only swaps snapshots.
#include <cstdint>
#include <memory>
#include <string>

#include "protocol/scene.h"
#include "protocol/server.h"
#include "trainer/engine/engine_volume.h"

namespace volpaint {

class Engine;

class WeightServer {
  public:
    // Starts listening (and says where); hashes the volume once for SCENE and volume fetches. A
    // volume held whole whose voxels take more than `pyramid_above` bytes is served with coarser
    // levels too (memory_pyramid.h), so renderers that cannot take it whole start coarse.
    WeightServer(const Engine& engine, protocol::ServerOptions options,
                 std::uint64_t pyramid_above = kOverviewBytes);

    // Publishes the newest weights of every material (never blocks).
    void publish(const Engine& engine);
    // Re-sends the scene when materials or the spec changed; when the engine holds another
    // volume (opened from the window), serves that one and names it in the scene, so renderers
    // fetch it.
    void update_scene(const Engine& engine);
    std::string status() const;
    protocol::Server& server() { return *server_; }

  private:
    void serve_voxels(const EngineVolume& voxels);

    std::uint64_t pyramid_above_;
    std::shared_ptr<const VoxelSource> served_;  // the voxels renderers may fetch
    protocol::VolumeIdentity volume_;
    std::unique_ptr<protocol::Server> server_;
    protocol::Scene scene_;
};

}  // namespace volpaint
