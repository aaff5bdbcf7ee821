#include "protocol/frame.h"

#include <cstring>

#include <zlib.h>

#include "common/base/enum_names.h"

namespace volpaint::protocol {

namespace {
constexpr EnumName<MessageType> kMessageNames[] = {
    {MessageType::Hello, "HELLO"},
    {MessageType::Scene, "SCENE"},
    {MessageType::GetWeights, "GET_WEIGHTS"},
    {MessageType::Weights, "WEIGHTS"},
    {MessageType::NotModified, "NOT_MODIFIED"},
    {MessageType::Error, "ERROR"},
    {MessageType::VolumeRequest, "VOLUME_REQUEST"},
    {MessageType::VolumeChunk, "VOLUME_CHUNK"},
    {MessageType::Source, "SOURCE"},
    {MessageType::BrickRequest, "BRICK_REQUEST"},
    {MessageType::Brick, "BRICK"},
};
}  // namespace

std::string to_string(MessageType type) {
    return name_of(kMessageNames, type);
}

bool is_known(std::uint16_t type) {
    return type >= static_cast<std::uint16_t>(MessageType::Hello) &&
           type <= static_cast<std::uint16_t>(MessageType::Brick);
}

namespace {
constexpr EnumName<ErrorCode> kErrorCodeNames[] = {
    {ErrorCode::BadMagic, "bad_magic"},
    {ErrorCode::BadCrc, "bad_crc"},
    {ErrorCode::FrameTooLarge, "frame_too_large"},
    {ErrorCode::TruncatedFrame, "truncated_frame"},
    {ErrorCode::UnknownType, "unknown_type"},
    {ErrorCode::VersionMismatch, "version_mismatch"},
    {ErrorCode::BadPayload, "bad_payload"},
    {ErrorCode::ExpectedHello, "expected_hello"},
    {ErrorCode::Unauthorized, "unauthorized"},
    {ErrorCode::HandshakeTimeout, "handshake_timeout"},
    {ErrorCode::IdleTimeout, "idle_timeout"},
    {ErrorCode::ServerFull, "server_full"},
    {ErrorCode::VolumeUnavailable, "volume_unavailable"},
    {ErrorCode::BadRequest, "bad_request"},
    {ErrorCode::Remote, "remote"},
};
}  // namespace

std::string to_string(ErrorCode code) {
    return name_of(kErrorCodeNames, code);
}

std::uint32_t crc32(std::span<const std::uint8_t> bytes) {
    return crc32_continue(static_cast<std::uint32_t>(::crc32_z(0, nullptr, 0)), bytes);
}

std::uint32_t crc32_continue(std::uint32_t crc, std::span<const std::uint8_t> bytes) {
    return static_cast<std::uint32_t>(::crc32_z(crc, bytes.data(), bytes.size()));
}

std::array<std::uint8_t, kHeaderBytes> encode_header(MessageType type, std::size_t payload_bytes,
                                                     std::uint32_t payload_crc,
                                                     std::uint16_t version) {
    std::array<std::uint8_t, kHeaderBytes> h{};
    std::memcpy(h.data(), kMagic, 4);
    const auto put16 = [&](std::size_t at, std::uint16_t v) {
        h[at] = std::uint8_t(v);
        h[at + 1] = std::uint8_t(v >> 8);
    };
    const auto put32 = [&](std::size_t at, std::uint32_t v) {
        for (int i = 0; i < 4; ++i) h[at + i] = std::uint8_t(v >> (8 * i));
    };
    put16(4, version);
    put16(6, static_cast<std::uint16_t>(type));
    put32(8, static_cast<std::uint32_t>(payload_bytes));
    put32(12, payload_crc);
    return h;
}

std::vector<std::uint8_t> encode_frame(MessageType type, std::span<const std::uint8_t> payload,
                                       std::uint16_t version) {
    const auto header = encode_header(type, payload.size(), crc32(payload), version);
    std::vector<std::uint8_t> frame(kHeaderBytes + payload.size());
    std::memcpy(frame.data(), header.data(), kHeaderBytes);
    if (!payload.empty()) std::memcpy(frame.data() + kHeaderBytes, payload.data(), payload.size());
    return frame;
}

}  // namespace volpaint::protocol
