#pragma once
// Every message's payload, encoded to a whole frame and decoded from one. Decoders throw
// ProtocolError (bad_payload) naming the message and the fault; they never trust a count.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "common/learning/weight_set.h"
#include "protocol/frame.h"
#include "protocol/scene.h"

namespace volpaint::protocol {

// Limits a decoder enforces before allocating anything.
// (Network shapes: kMaxWeightSetInputs and kMaxWeightSetHidden, common/learning/weight_set.h;
// materials per SCENE and WEIGHTS: kMaxMaterials, common/paint/paint_limits.h.)
inline constexpr std::size_t kMaxChunkBytes = 4u << 20;
// A real scene is a few KiB (9 materials: about 2 KiB); a hostile one must cost little.
inline constexpr std::size_t kMaxSceneBytes = 1u << 20;
// JSON nesting of any message: kMaxJsonDepth (common/base/json_limits.h), counted before parsing.

struct Hello {  // client -> server, JSON
    std::string client = "volpaint";
    std::string token;  // empty: none presented
};
struct Welcome {  // server -> client HELLO, JSON
    std::string server = "volpaint-trainer";
    bool token_required = false;
};
struct ErrorMessage {  // JSON
    std::string code;  // to_string(ErrorCode)
    std::string reason;
    bool fatal = true;  // fatal: the sender closes the connection after it
};
struct WeightsMessage {
    std::uint64_t generation = 0;  // the server's publish count; 0 never goes out
    std::vector<WeightSet> sets;
};
struct VolumeRequest {
    std::uint64_t hash = 0;    // which volume (must match the server's)
    std::uint64_t offset = 0;  // first byte wanted; a resumed fetch starts where it stopped
    std::uint64_t length = 0;  // 0: to the end
};
struct VolumeChunk {
    std::uint64_t hash = 0;
    std::uint64_t offset = 0;
    std::uint64_t total = 0;
    std::span<const std::uint8_t> bytes;  // views the frame's payload
};
inline constexpr std::size_t kVolumeChunkHeaderBytes = 24;

std::vector<std::uint8_t> encode(const Hello& m);
std::vector<std::uint8_t> encode(const Welcome& m);
// SCENE and WEIGHTS with more than kMaxMaterials materials, which every receiver refuses, are
// not sent: these throw ProtocolError (bad_payload) naming the count instead.
std::vector<std::uint8_t> encode(const Scene& m);
std::vector<std::uint8_t> encode_get_weights(std::uint64_t generation_held);
std::vector<std::uint8_t> encode(const WeightsMessage& m);
std::vector<std::uint8_t> encode_not_modified(std::uint64_t generation);
std::vector<std::uint8_t> encode(const ErrorMessage& m);
std::vector<std::uint8_t> encode(const VolumeRequest& m);
// The chunk header's 24 payload bytes; the caller sends header, these and the bytes, and the CRC
// covers both (see volume_chunk_crc).
std::array<std::uint8_t, kVolumeChunkHeaderBytes> encode_chunk_fields(const VolumeChunk& m);
std::uint32_t volume_chunk_crc(const VolumeChunk& m);
std::vector<std::uint8_t> encode(const VolumeChunk& m);

Hello decode_hello(const Frame& f);
Welcome decode_welcome(const Frame& f);
Scene decode_scene(const Frame& f);
std::uint64_t decode_get_weights(const Frame& f);
WeightsMessage decode_weights(const Frame& f);
std::uint64_t decode_not_modified(const Frame& f);
ErrorMessage decode_error(const Frame& f);
VolumeRequest decode_volume_request(const Frame& f);
VolumeChunk decode_volume_chunk(const Frame& f);  // bytes view f.payload

}  // namespace volpaint::protocol
