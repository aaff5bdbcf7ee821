#pragma once
// A trainer's voxels as a VoxelSource on the renderer's side: each brick is asked for over a
// connection of this source's own (BRICK_REQUEST), comes in its stored type, is checked against
// its XXH64 and kept. That connection runs on a thread of its own, so inflating and hashing bricks
// costs the frame loop nothing, and no call but read() and open() ever waits on the network:
//
//   auto source = RemoteSource::open(options, 5s);        // waits for the server's SOURCE
//   // every frame, what is on screen first:
//   source->request(visible_bricks);
//   for (const BrickKey& k : visible_bricks)
//       if (auto bytes = source->brick(k)) upload(k, *bytes);
//   // a worker that needs a box now:
//   source->read(level, box, out);                        // blocks up to read_timeout
//
// It reconnects as the Client does (same options) and then asks only for the bricks it does not
// hold; bricks are kept for the life of the source unless set_budget bounds them (an atlas in
// front of it decides what stays on the GPU).
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "common/volume/brick_grid.h"
#include "common/volume/voxel_source.h"
#include "protocol/brick_store.h"
#include "protocol/client_options.h"

namespace asio {
class io_context;
}

namespace volpaint::protocol {

class ClientConnection;

class RemoteSource final : public VoxelSource {
  public:
    // Connects and waits up to `timeout` for the server's SOURCE; throws std::runtime_error naming
    // the server and why (no connection, refused, no source served) when it does not come.
    static std::unique_ptr<RemoteSource> open(
        ClientOptions options, std::chrono::milliseconds timeout,
        std::chrono::milliseconds read_timeout = std::chrono::milliseconds(10000));
    // The same without waiting: described() says when the SOURCE has come (only then do
    // layout(), grid(), request() and brick() answer for it).
    static std::unique_ptr<RemoteSource> connect(
        ClientOptions options,
        std::chrono::milliseconds read_timeout = std::chrono::milliseconds(10000));
    // Whether the server's SOURCE has come; never waits.
    bool described();
    ~RemoteSource() override;
    RemoteSource(const RemoteSource&) = delete;
    RemoteSource& operator=(const RemoteSource&) = delete;

    const SourceLayout& layout() const override { return description_.layout; }
    // Requests the bricks covering the box (behind the frame loop's), waits for them up to
    // read_timeout and copies the box out. Throws VolumeError naming the server and why: bricks
    // the server cannot read, the source gone, or the time out (a box outside the level:
    // check_read's std::out_of_range, as every source).
    void read(int level, const VoxelBox& box, std::span<std::byte> out) const override;
    std::string name() const override;  // "server HOST:PORT source xxh64:..."

    const SourceDescription& description() const { return description_; }
    BrickGrid grid(int level) const { return description_.grid(level); }

    // Never waits. Replaces the list of bricks wanted (most urgent first); the next request on the
    // wire carries it, without the ones held. The same list again costs nothing; keys off the
    // grid are left out.
    void request(std::span<const BrickKey> bricks);
    // The brick's stored voxels (its box, channel fastest, then x, y, z), or null until it came.
    BrickBytes brick(const BrickKey& key) const;
    BrickStats stats() const { return store_->stats(); }
    // Held bricks past `bytes` are dropped, least recently asked for first, keeping every one
    // the last request() named and levels `pinned_from` and coarser (BrickStore::set_budget).
    void set_budget(std::size_t bytes, int pinned_from) { store_->set_budget(bytes, pinned_from); }
    std::string connection_error() const { return store_->connection_error(); }

  private:
    RemoteSource(ClientOptions options, std::chrono::milliseconds read_timeout);
    WireBrick wire(const BrickKey& key) const;
    bool on_grid(const BrickKey& key, int levels) const;
    void wake() const;  // tells the connection's thread that the wanted lists changed
    void run();

    std::string server_;
    std::chrono::milliseconds read_timeout_;
    std::shared_ptr<BrickStore> store_ = std::make_shared<BrickStore>();
    std::unique_ptr<asio::io_context> io_;
    std::shared_ptr<ClientConnection> connection_;
    SourceDescription description_;
    std::atomic<bool> stop_{false};
    std::thread thread_;  // last: started once everything above is built
};

}  // namespace volpaint::protocol
