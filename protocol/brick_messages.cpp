#include "protocol/brick_messages.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "protocol/byte_io.h"
#include "protocol/source_description.h"

namespace volpaint::protocol {

namespace {

constexpr std::uint8_t kAgain = 1;

void expect_type(const Frame& f, MessageType type) {
    if (f.type != type)
        throw ProtocolError(ErrorCode::BadPayload,
                            "expected a " + to_string(type) + " frame, got " + to_string(f.type));
}

int checked_level(std::uint8_t level, const char* what) {
    if (level >= kMaxSourceLevels)
        throw ProtocolError(ErrorCode::BadRequest, std::string(what) + ": level " +
                                                       std::to_string(level) + ", at most " +
                                                       std::to_string(kMaxSourceLevels - 1));
    return level;
}

}  // namespace

std::vector<std::uint8_t> encode(const BrickRequest& m) {
    ByteWriter w;
    w.reserve(12 + m.bricks.size() * 10);
    w.put(m.source);
    w.put(static_cast<std::uint32_t>(m.bricks.size()));
    for (const auto& b : m.bricks) {
        w.put(static_cast<std::uint8_t>(b.brick.level));
        w.put(static_cast<std::uint8_t>(b.again ? kAgain : 0));
        w.put(b.brick.index);
    }
    return encode_frame(MessageType::BrickRequest, w.bytes());
}

void seal_brick_frame(const BrickMessage& m, std::vector<std::uint8_t>& frame) {
    std::uint8_t* f = frame.data() + kHeaderBytes;
    const auto level = static_cast<std::uint8_t>(m.brick.level);
    const auto encoding = static_cast<std::uint8_t>(m.encoding);
    std::memcpy(f, &m.source, 8);
    std::memcpy(f + 8, &m.brick.index, 8);
    std::memcpy(f + 16, &level, 1);
    std::memcpy(f + 17, &encoding, 1);
    std::memcpy(f + 18, &m.raw_bytes, 4);
    std::memcpy(f + 22, &m.hash, 8);
    const auto payload = std::span(frame).subspan(kHeaderBytes);
    const auto header = encode_header(MessageType::Brick, payload.size(), crc32(payload));
    std::memcpy(frame.data(), header.data(), kHeaderBytes);
}

std::vector<std::uint8_t> encode(const BrickMessage& m) {
    std::vector<std::uint8_t> frame(kBrickDataOffset + m.data.size());
    std::copy(m.data.begin(), m.data.end(), frame.begin() + kBrickDataOffset);
    seal_brick_frame(m, frame);
    return frame;
}

BrickRequest decode_brick_request(const Frame& f) {
    expect_type(f, MessageType::BrickRequest);
    ByteReader r(f.payload, "BRICK_REQUEST");
    BrickRequest m;
    m.source = r.get<std::uint64_t>();
    const auto count = r.get<std::uint32_t>();
    if (count > kMaxBricksPerRequest)
        throw ProtocolError(ErrorCode::BadRequest, "BRICK_REQUEST asks for " +
                                                       std::to_string(count) + " bricks, at most " +
                                                       std::to_string(kMaxBricksPerRequest) +
                                                       " at once");
    if (r.remaining() != std::size_t(count) * 10)
        throw ProtocolError(ErrorCode::BadPayload,
                            "BRICK_REQUEST names " + std::to_string(count) + " bricks in " +
                                std::to_string(r.remaining()) + " bytes (10 each)");
    m.bricks.reserve(count);
    for (std::uint32_t i = 0; i < count; ++i) {
        BrickWant want;
        want.brick.level = checked_level(r.get<std::uint8_t>(), "BRICK_REQUEST");
        want.again = (r.get<std::uint8_t>() & kAgain) != 0;
        want.brick.index = r.get<std::uint64_t>();
        m.bricks.push_back(want);
    }
    return m;
}

BrickMessage decode_brick(const Frame& f) {
    expect_type(f, MessageType::Brick);
    ByteReader r(f.payload, "BRICK");
    BrickMessage m;
    m.source = r.get<std::uint64_t>();
    m.brick.index = r.get<std::uint64_t>();
    const auto level = r.get<std::uint8_t>();
    if (level >= kMaxSourceLevels)
        throw ProtocolError(ErrorCode::BadPayload, "BRICK of level " + std::to_string(level));
    m.brick.level = level;
    const auto encoding = r.get<std::uint8_t>();
    if (encoding > static_cast<std::uint8_t>(BrickEncoding::Unreadable))
        throw ProtocolError(ErrorCode::BadPayload,
                            "BRICK with unknown encoding " + std::to_string(encoding));
    m.encoding = static_cast<BrickEncoding>(encoding);
    m.raw_bytes = r.get<std::uint32_t>();
    m.hash = r.get<std::uint64_t>();
    m.data = r.take(r.remaining());
    return m;
}

}  // namespace volpaint::protocol
