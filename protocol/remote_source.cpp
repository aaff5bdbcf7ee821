#include "protocol/remote_source.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include <asio.hpp>

#include "common/base/volume_error.h"
#include "common/volume/read_checks.h"
#include "common/volume/volume_hash.h"
#include "protocol/client_connection.h"

namespace volpaint::protocol {

namespace {

// Copies the part of one brick that lies in `box` into `out` (the box's own layout).
void copy_overlap(const VoxelBox& brick, const std::vector<std::uint8_t>& bytes,
                  const VoxelBox& box, std::size_t voxel, std::span<std::byte> out) {
    std::array<std::int64_t, 3> lo, hi;
    for (int a = 0; a < 3; ++a) {
        lo[a] = std::max(brick.lo[a], box.lo[a]);
        hi[a] = std::min(brick.hi[a], box.hi[a]);
    }
    const auto bx = brick.hi[0] - brick.lo[0], by = brick.hi[1] - brick.lo[1];
    const auto ox = box.hi[0] - box.lo[0], oy = box.hi[1] - box.lo[1];
    const std::size_t row = std::size_t(hi[0] - lo[0]) * voxel;
    for (std::int64_t z = lo[2]; z < hi[2]; ++z)
        for (std::int64_t y = lo[1]; y < hi[1]; ++y) {
            const auto from =
                ((z - brick.lo[2]) * by + (y - brick.lo[1])) * bx + (lo[0] - brick.lo[0]);
            const auto to = ((z - box.lo[2]) * oy + (y - box.lo[1])) * ox + (lo[0] - box.lo[0]);
            std::memcpy(out.data() + std::size_t(to) * voxel,
                        bytes.data() + std::size_t(from) * voxel, row);
        }
}

}  // namespace

std::unique_ptr<RemoteSource> RemoteSource::open(ClientOptions options,
                                                 std::chrono::milliseconds timeout,
                                                 std::chrono::milliseconds read_timeout) {
    std::unique_ptr<RemoteSource> source(new RemoteSource(std::move(options), read_timeout));
    if (!source->store_->wait_bound(std::chrono::steady_clock::now() + timeout)) {
        const std::string why = source->store_->connection_error();
        throw std::runtime_error(
            source->server_ + ": no brick source within " + std::to_string(timeout.count()) +
            " ms" + (why.empty() ? std::string(" (connected; it serves none)") : " (" + why + ")"));
    }
    source->description_ = *source->store_->source();
    return source;
}

std::unique_ptr<RemoteSource> RemoteSource::connect(ClientOptions options,
                                                    std::chrono::milliseconds read_timeout) {
    return std::unique_ptr<RemoteSource>(new RemoteSource(std::move(options), read_timeout));
}

bool RemoteSource::described() {
    if (!description_.empty()) return true;
    if (auto bound = store_->source()) description_ = *bound;
    return !description_.empty();
}

RemoteSource::RemoteSource(ClientOptions options, std::chrono::milliseconds read_timeout)
    : server_("server " + options.server.to_string()),
      read_timeout_(read_timeout),
      io_(std::make_unique<asio::io_context>(1)) {
    if (options.name == "volpaint-renderer") options.name = "volpaint-renderer-bricks";
    connection_ = std::make_shared<ClientConnection>(*io_, std::move(options));
    connection_->attach_bricks(store_);
    thread_ = std::thread([this] { run(); });
}

RemoteSource::~RemoteSource() {
    stop_ = true;
    io_->stop();
    thread_.join();
    connection_.reset();  // before the io_context its handlers belong to
}

void RemoteSource::run() {
    connection_->start();
    while (!stop_) {
        io_->run_one_for(std::chrono::milliseconds(20));  // sleeps until the socket has news
        connection_->poll();  // the rest of what is ready, then the liveness checks
    }
}

void RemoteSource::wake() const {
    asio::post(*io_, [weak = std::weak_ptr<ClientConnection>(connection_)] {
        if (auto c = weak.lock()) c->bricks_wanted();
    });
}

std::string RemoteSource::name() const {
    return server_ + " source " + format_volume_hash(description_.id);
}

WireBrick RemoteSource::wire(const BrickKey& key) const {
    return {key.level, std::uint64_t(grid(key.level).linear(key.index))};
}

void RemoteSource::request(std::span<const BrickKey> bricks) {
    std::vector<WireBrick> list;
    list.reserve(bricks.size());
    const auto levels = int(description_.layout.levels.size());
    for (const auto& k : bricks)
        if (on_grid(k, levels)) list.push_back(wire(k));
    store_->want(std::move(list));
    wake();
}

bool RemoteSource::on_grid(const BrickKey& key, int levels) const {
    if (key.level < 0 || key.level >= levels) return false;
    const auto counts = grid(key.level).counts();
    for (int a = 0; a < 3; ++a)
        if (key.index[a] < 0 || key.index[a] >= counts[a]) return false;
    return true;
}

BrickBytes RemoteSource::brick(const BrickKey& key) const {
    if (!on_grid(key, int(description_.layout.levels.size()))) return nullptr;
    return store_->brick(wire(key));
}

void RemoteSource::read(int level, const VoxelBox& box, std::span<std::byte> out) const {
    check_read(layout(), level, box, out.size(), name());
    if (box.empty()) return;
    const std::size_t voxel = voxel_bytes(layout());
    const BrickGrid g = grid(level);
    const auto first = g.brick_of(box.lo[0], box.lo[1], box.lo[2]);
    const auto last = g.brick_of(box.hi[0] - 1, box.hi[1] - 1, box.hi[2] - 1);
    std::vector<WireBrick> needed;
    for (auto z = first[2]; z <= last[2]; ++z)
        for (auto y = first[1]; y <= last[1]; ++y)
            for (auto x = first[0]; x <= last[0]; ++x)
                needed.push_back({level, std::uint64_t(g.linear({x, y, z}))});
    store_->want_also(needed);
    wake();
    std::size_t missing = 0;
    const std::string why =
        store_->wait(needed, std::chrono::steady_clock::now() + read_timeout_, missing);
    if (missing > 0) {
        const std::string connection = store_->connection_error();
        throw VolumeError(name(),
                          !why.empty()
                              ? why
                              : std::to_string(missing) + " of " + std::to_string(needed.size()) +
                                    " bricks not received within " +
                                    std::to_string(read_timeout_.count()) + " ms" +
                                    (connection.empty() ? std::string() : " (" + connection + ")"));
    }
    for (const auto& b : needed)
        copy_overlap(g.box(g.unlinear(std::int64_t(b.index))), *store_->brick(b), box, voxel, out);
}

}  // namespace volpaint::protocol
