#pragma once
// The frame: the unit of everything on the wire (see protocol/README.md, section "Frames").
// A 16-byte little-endian header, then the payload:
//   offset 0  magic          4 bytes "VPWF"
//   offset 4  version        uint16   kProtocolVersion
//   offset 6  type           uint16   MessageType
//   offset 8  payload length uint32   <= the receiver's maximum (hard cap kMaxPayloadBytes)
//   offset 12 payload CRC-32 uint32   IEEE 802.3 (zlib's crc32)
// The header layout never changes between protocol versions, so a peer of any version can read
// an ERROR that says "version mismatch".
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace volpaint::protocol {

inline constexpr std::uint8_t kMagic[4] = {'V', 'P', 'W', 'F'};
// 3: SOURCE, BRICK_REQUEST and BRICK (a volume read brick by brick, in its stored type); a peer
// of version 2 or older is refused with version_mismatch, naming both versions. (2: each WEIGHTS
// record ends with its position box, common/learning/weight_set.h.)
inline constexpr std::uint16_t kProtocolVersion = 3;
inline constexpr std::size_t kHeaderBytes = 16;
// Hard cap on any payload (a VOLUME_CHUNK is at most 4 MiB; SCENE JSON is a few KiB).
inline constexpr std::size_t kMaxPayloadBytes = 16u << 20;
// What a server accepts from a client: clients only send small requests.
inline constexpr std::size_t kMaxClientPayloadBytes = 64u << 10;

enum class MessageType : std::uint16_t {
    Hello = 1,          // client -> server: name, token; server -> client: accepted
    Scene = 2,          // server -> client: JSON Scene
    GetWeights = 3,     // client -> server: newest generation held (0 = none)
    Weights = 4,        // server -> client: generation and every material's WeightSet
    NotModified = 5,    // server -> client: nothing newer than the generation asked for
    Error = 6,          // either way: JSON {code, reason, fatal}
    VolumeRequest = 7,  // client -> server: volume hash, offset, length
    VolumeChunk = 8,    // server -> client: volume hash, offset, total, bytes
    Source = 9,         // server -> client: JSON layout of the source bricks are read from
    BrickRequest = 10,  // client -> server: source id, bricks wanted, most urgent first
    Brick = 11,         // server -> client: one brick's stored voxels and their XXH64
};
std::string to_string(MessageType type);  // "HELLO", ..., or "type 42"
bool is_known(std::uint16_t type);

// Why a peer is refused; the wire name ("bad_crc") travels in ERROR frames.
enum class ErrorCode {
    BadMagic,
    BadCrc,
    FrameTooLarge,
    TruncatedFrame,
    UnknownType,
    VersionMismatch,
    BadPayload,
    ExpectedHello,
    Unauthorized,
    HandshakeTimeout,
    IdleTimeout,
    ServerFull,
    VolumeUnavailable,
    BadRequest,
    Remote,  // an ERROR received from the peer, code kept in the message
};
std::string to_string(ErrorCode code);

// A peer broke the protocol; what() names the reason (the caller adds the peer's address).
class ProtocolError : public std::runtime_error {
  public:
    ProtocolError(ErrorCode code, const std::string& reason)
        : std::runtime_error(reason), code_(code) {}
    ErrorCode code() const { return code_; }

  private:
    ErrorCode code_;
};

struct Frame {
    std::uint16_t version = kProtocolVersion;
    MessageType type = MessageType::Error;
    std::vector<std::uint8_t> payload;
};

std::uint32_t crc32(std::span<const std::uint8_t> bytes);
// The CRC of (bytes seen so far, then these), given the CRC of the bytes seen so far.
std::uint32_t crc32_continue(std::uint32_t crc, std::span<const std::uint8_t> bytes);

// The 16 header bytes for a payload of this length and CRC.
std::array<std::uint8_t, kHeaderBytes> encode_header(MessageType type, std::size_t payload_bytes,
                                                     std::uint32_t payload_crc,
                                                     std::uint16_t version = kProtocolVersion);
// Header plus payload in one buffer.
std::vector<std::uint8_t> encode_frame(MessageType type, std::span<const std::uint8_t> payload,
                                       std::uint16_t version = kProtocolVersion);

}  // namespace volpaint::protocol
