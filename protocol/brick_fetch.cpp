#include "protocol/brick_fetch.h"

#include "common/volume/volume_hash.h"
#include "protocol/log_text.h"

namespace volpaint::protocol {

namespace {
std::string brick_name(const WireBrick& b) {
    return "brick " + std::to_string(b.index) + " of level " + std::to_string(b.level);
}
}  // namespace

BrickFetch::BrickFetch(std::shared_ptr<BrickStore> store) : store_(std::move(store)) {}

void BrickFetch::on_connected() {
    source_on_connection_ = false;
    asked_.clear();
    delivered_.clear();
    version_sent_ = again_due_ = false;
    store_->count_connection();
}

void BrickFetch::on_source(const SourceDescription& source, const std::string& server) {
    if (!source_ && !source.empty()) {
        source_ = source;
        store_->bind(source);
    }
    if (!source_) return;  // nothing served yet: the first source served binds
    if (source.empty() || source.id != source_->id) {
        store_->fail_all(server + " now serves " +
                         (source.empty() ? std::string("no bricks")
                                         : "source " + format_volume_hash(source.id)) +
                         ", not source " + format_volume_hash(source_->id));
        return;
    }
    source_on_connection_ = true;
}

std::string BrickFetch::on_brick(const BrickMessage& m, std::size_t payload_bytes,
                                 const std::string& server) {
    if (!source_ || m.source != source_->id) return {};  // a stream for a replaced source
    const auto levels = source_->layout.levels.size();
    if (std::size_t(m.brick.level) >= levels ||
        m.brick.index >= source_->brick_count(m.brick.level))
        throw ProtocolError(ErrorCode::BadPayload,
                            "BRICK: " + brick_name(m.brick) + " lies outside the source's grid");
    const std::size_t expected = source_->brick_bytes(m.brick.level, m.brick.index);
    const auto key = pack(m.brick);
    asked_.erase(key);
    delivered_.insert(key);
    if (m.encoding == BrickEncoding::Unreadable) {
        const std::string reason(m.data.begin(), m.data.end());
        store_->unreadable(
            m.brick, server + ": cannot read " + brick_name(m.brick) + ": " + log_safe(reason));
        return {};
    }
    if (m.raw_bytes != expected)
        throw ProtocolError(ErrorCode::BadPayload, "BRICK: " + brick_name(m.brick) + " says " +
                                                       std::to_string(m.raw_bytes) +
                                                       " bytes, its box holds " +
                                                       std::to_string(expected));
    auto bytes = decoder_.decode(m.encoding, m.data, expected);
    const std::uint64_t got = xxh64(bytes);
    if (got != m.hash) {
        store_->count_hash_failure();
        const bool last = ++hash_failures_[key] >= kHashAttempts;
        const std::string line = server + ": " + brick_name(m.brick) +
                                 " failed its hash check (sent " + format_volume_hash(m.hash) +
                                 ", received " + format_volume_hash(got) + ")";
        if (last) {
            store_->unreadable(m.brick, line + " " + std::to_string(kHashAttempts) + " times");
            return line + "; giving up on it";
        }
        again_due_ = true;
        return line + "; asking for it again";
    }
    store_->put(m.brick, std::make_shared<const std::vector<std::uint8_t>>(std::move(bytes)),
                payload_bytes);
    return {};
}

std::optional<BrickRequest> BrickFetch::next_request() {
    if (!source_on_connection_) return std::nullopt;
    const std::uint64_t version = store_->wants_version();
    const bool changed = !version_sent_ || version != sent_version_;
    auto wanted = store_->outstanding(kMaxBricksPerRequest);
    const bool more = asked_.empty() && !wanted.empty();
    if (!changed && !again_due_ && !more) return std::nullopt;
    if (wanted.empty() && asked_.empty()) {  // nothing queued there to cancel
        version_sent_ = true;
        sent_version_ = version;
        return std::nullopt;
    }
    BrickRequest request{source_->id, {}};
    asked_.clear();
    for (const auto& b : wanted) {
        const auto key = pack(b);
        request.bricks.push_back({b, delivered_.count(key) > 0});
        asked_.insert(key);
    }
    version_sent_ = true;
    sent_version_ = version;
    again_due_ = false;
    store_->count_request();
    return request;
}

}  // namespace volpaint::protocol
