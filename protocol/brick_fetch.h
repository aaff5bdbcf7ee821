#pragma once
// One client connection's half of the brick messages, on that connection's thread: binds the
// BrickStore to the server's SOURCE, checks and decodes each BRICK into it, and decides when a
// BRICK_REQUEST is due. The store outlives connections; what was asked and delivered on the
// connection now open is this object's, forgotten at each new one, so a renderer that reconnects
// asks again for exactly the bricks it does not hold.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "protocol/brick_codec.h"
#include "protocol/brick_messages.h"
#include "protocol/brick_store.h"
#include "protocol/source_description.h"

namespace volpaint::protocol {

class BrickFetch {
  public:
    static constexpr int kHashAttempts = 3;
    explicit BrickFetch(std::shared_ptr<BrickStore> store);
    BrickStore& store() { return *store_; }

    void on_connected();  // nothing asked or delivered on the new connection yet
    // The first SOURCE binds the store; one naming other voxels (or none) fails it for good.
    void on_source(const SourceDescription& source, const std::string& server);
    // Takes one BRICK; returns a line for the log when its hash failed ("" otherwise): it is then
    // asked again, up to kHashAttempts times in all, after which it counts as unreadable. Throws
    // ProtocolError (bad_payload) for a brick off the grid, of another size than its box, or whose
    // data does not decode to that size.
    std::string on_brick(const BrickMessage& brick, std::size_t payload_bytes,
                         const std::string& server);
    // The request to send now: when the wanted lists changed, a hash failed, or everything asked
    // on this connection came and more is wanted.
    std::optional<BrickRequest> next_request();

  private:
    std::shared_ptr<BrickStore> store_;
    std::optional<SourceDescription> source_;
    bool source_on_connection_ = false;
    std::unordered_set<std::uint64_t> asked_, delivered_;  // on this connection, pack()ed
    std::uint64_t sent_version_ = 0;
    bool version_sent_ = false, again_due_ = false;
    std::unordered_map<std::uint64_t, int> hash_failures_;  // per brick, across connections
    BrickDecoder decoder_;
};

}  // namespace volpaint::protocol
