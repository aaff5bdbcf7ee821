#pragma once
// The bricks a RemoteSource holds and wants, shared between the threads that read it (the
// renderer's frame loop, workers in read()) and the connection's own thread that fills it. Every
// member is thread-safe; none waits on the network except wait().
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "protocol/brick_messages.h"
#include "protocol/source_description.h"

namespace volpaint::protocol {

struct BrickStats {
    std::uint64_t bricks_received = 0;  // BRICK frames that passed every check
    std::uint64_t bytes_received = 0;   // BRICK payloads as they came (compressed or not)
    std::uint64_t voxel_bytes = 0;      // the stored voxels those carried
    std::uint64_t hash_failures = 0;    // bricks whose XXH64 did not match: asked again
    std::uint64_t duplicates = 0;       // bricks that came while already held
    std::uint64_t requests_sent = 0;    // BRICK_REQUEST frames
    std::uint64_t connections = 0;      // connections the source was served on
    std::uint64_t evicted = 0;          // held bricks dropped to stay within the budget
    std::uint64_t held_bytes = 0;       // the stored voxels held now
};

using BrickBytes = std::shared_ptr<const std::vector<std::uint8_t>>;

class BrickStore {
  public:
    // The connection's side.
    void bind(const SourceDescription& source);  // the first SOURCE; later ones must match
    std::optional<SourceDescription> source() const;
    // Wanted and neither held nor failed, the frame loop's list first, at most `max`.
    std::vector<WireBrick> outstanding(std::size_t max) const;
    std::uint64_t wants_version() const;  // bumped whenever the wanted lists change
    void put(const WireBrick& brick, BrickBytes bytes, std::size_t wire_bytes);
    void unreadable(const WireBrick& brick, const std::string& reason);
    void count_hash_failure();
    void count_request();
    void count_connection();
    // The source is gone for good (the server serves another): every wait ends with `reason`.
    void fail_all(const std::string& reason);
    void set_connection_error(const std::string& text);

    // The readers' side.
    // Replaces the frame loop's list (most urgent first); bricks no longer in it are not sent
    // any more unless read() wants them. Held bricks in it are what the frame loop reads next:
    // they count as used now, and are never dropped while the list names them.
    void want(std::vector<WireBrick> bricks);
    // Past `bytes` of held voxels, each new list drops held bricks the list does not name, least
    // recently named first, never those read() still waits for nor those of level `pinned_from`
    // and coarser (what a renderer holds whole). 0: nothing is dropped (the default).
    void set_budget(std::size_t bytes, int pinned_from);
    // Adds read()'s bricks behind the frame loop's; they stay wanted until they come.
    void want_also(const std::vector<WireBrick>& bricks);
    BrickBytes brick(const WireBrick& brick) const;
    // Until every brick is held, or one failed (its reason), or the deadline (""): returns why
    // not all came, "" when they did. `missing` counts those still not held.
    std::string wait(const std::vector<WireBrick>& bricks,
                     std::chrono::steady_clock::time_point deadline, std::size_t& missing) const;
    // Until the source is bound or the deadline; false at the deadline.
    bool wait_bound(std::chrono::steady_clock::time_point deadline) const;
    BrickStats stats() const;
    std::string connection_error() const;

  private:
    bool settled(std::uint64_t key) const;  // held or failed; mutex held
    void trim();                            // mutex held
    mutable std::mutex mutex_;
    mutable std::condition_variable changed_;
    std::optional<SourceDescription> source_;
    std::unordered_map<std::uint64_t, BrickBytes> held_;
    std::unordered_map<std::uint64_t, std::string> failed_;
    std::vector<WireBrick> frame_wants_, read_wants_;
    std::uint64_t wants_version_ = 0;
    std::string fatal_, connection_error_;
    BrickStats stats_;
    std::size_t budget_ = 0;
    int pinned_from_ = 0;
    std::uint64_t tick_ = 0;                                 // bumped by each new frame list
    std::unordered_map<std::uint64_t, std::uint64_t> used_;  // held key -> tick last named
};

}  // namespace volpaint::protocol
