#include "protocol/frame.h"

#include <cstring>

#include <zlib.h>

namespace volpaint::protocol {

std::string to_string(MessageType type) {
    switch (type) {
        case MessageType::Hello:
            return "HELLO";
        case MessageType::Scene:
            return "SCENE";
        case MessageType::GetWeights:
            return "GET_WEIGHTS";
        case MessageType::Weights:
            return "WEIGHTS";
        case MessageType::NotModified:
            return "NOT_MODIFIED";
        case MessageType::Error:
            return "ERROR";
        case MessageType::VolumeRequest:
            return "VOLUME_REQUEST";
        case MessageType::VolumeChunk:
            return "VOLUME_CHUNK";
    }
    return "type " + std::to_string(static_cast<unsigned>(type));
}

bool is_known(std::uint16_t type) {
    return type >= static_cast<std::uint16_t>(MessageType::Hello) &&
           type <= static_cast<std::uint16_t>(MessageType::VolumeChunk);
}

std::string to_string(ErrorCode code) {
    switch (code) {
        case ErrorCode::BadMagic:
            return "bad_magic";
        case ErrorCode::BadCrc:
            return "bad_crc";
        case ErrorCode::FrameTooLarge:
            return "frame_too_large";
        case ErrorCode::TruncatedFrame:
            return "truncated_frame";
        case ErrorCode::UnknownType:
            return "unknown_type";
        case ErrorCode::VersionMismatch:
            return "version_mismatch";
        case ErrorCode::BadPayload:
            return "bad_payload";
        case ErrorCode::ExpectedHello:
            return "expected_hello";
        case ErrorCode::Unauthorized:
            return "unauthorized";
        case ErrorCode::HandshakeTimeout:
            return "handshake_timeout";
        case ErrorCode::IdleTimeout:
            return "idle_timeout";
        case ErrorCode::ServerFull:
            return "server_full";
        case ErrorCode::VolumeUnavailable:
            return "volume_unavailable";
        case ErrorCode::BadRequest:
            return "bad_request";
        case ErrorCode::Remote:
            return "remote";
    }
    return "unknown";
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
