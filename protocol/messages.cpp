#include "protocol/messages.h"

#include <algorithm>
#include <cstring>

#include <nlohmann/json.hpp>

#include "common/base/json_limits.h"
#include "common/paint/paint_limits.h"
#include "protocol/byte_io.h"

namespace volpaint::protocol {

namespace {

void expect_type(const Frame& f, MessageType type) {
    if (f.type != type)
        throw ProtocolError(ErrorCode::BadPayload,
                            "expected a " + to_string(type) + " frame, got " + to_string(f.type));
}

std::vector<std::uint8_t> json_frame(MessageType type, const nlohmann::json& j) {
    // Replace, not throw, on invalid UTF-8: a reason may quote a bad peer's bytes.
    const std::string text = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    return encode_frame(type,
                        std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

// Parses the payload as a JSON object and hands it to read; any fault becomes bad_payload.
template <typename Read>
auto from_json_payload(const Frame& f, MessageType type, Read read) {
    expect_type(f, type);
    if (json_nesting_depth(f.payload) > kMaxJsonDepth)
        throw ProtocolError(ErrorCode::BadPayload, to_string(type) +
                                                       " payload nests JSON deeper than " +
                                                       std::to_string(kMaxJsonDepth) + " levels");
    try {
        const auto j = nlohmann::json::parse(f.payload.begin(), f.payload.end());
        if (!j.is_object()) throw std::invalid_argument("not a JSON object");
        return read(j);
    } catch (const ProtocolError&) {
        throw;
    } catch (const std::exception& e) {
        throw ProtocolError(ErrorCode::BadPayload,
                            to_string(type) + " payload is not valid: " + e.what());
    }
}

std::vector<std::uint8_t> u64_frame(MessageType type, std::uint64_t value) {
    ByteWriter w;
    w.put(value);
    return encode_frame(type, w.bytes());
}

std::uint64_t u64_payload(const Frame& f, MessageType type) {
    expect_type(f, type);
    const std::string what = to_string(type);
    ByteReader r(f.payload, what.c_str());
    const auto value = r.get<std::uint64_t>();
    r.expect_end();
    return value;
}

// One record of common/learning/weight_set.h's codec; its faults become bad_payload.
WeightSet read_weight_set(std::span<const std::uint8_t>& bytes) {
    try {
        return decode_weight_set(bytes);
    } catch (const std::invalid_argument& e) {
        throw ProtocolError(ErrorCode::BadPayload, std::string("WEIGHTS: ") + e.what());
    }
}

// The receiver's refusal, also the sender's: a message every renderer drops is not sent.
void check_material_count(const char* message, std::size_t count) {
    if (count > kMaxMaterials)
        throw ProtocolError(ErrorCode::BadPayload, std::string(message) + ": " +
                                                       std::to_string(count) + " materials; " +
                                                       material_limit_reason());
}

}  // namespace

std::vector<std::uint8_t> encode(const Hello& m) {
    nlohmann::json j{{"client", m.client}};
    if (!m.token.empty()) j["token"] = m.token;
    return json_frame(MessageType::Hello, j);
}

std::vector<std::uint8_t> encode(const Welcome& m) {
    return json_frame(MessageType::Hello, {{"server", m.server},
                                           {"protocol", kProtocolVersion},
                                           {"token_required", m.token_required}});
}

std::vector<std::uint8_t> encode(const Scene& m) {
    check_material_count("SCENE", m.materials.size());
    return json_frame(MessageType::Scene, nlohmann::json(m));
}

std::vector<std::uint8_t> encode_get_weights(std::uint64_t generation_held) {
    return u64_frame(MessageType::GetWeights, generation_held);
}

std::vector<std::uint8_t> encode(const WeightsMessage& m) {
    check_material_count("WEIGHTS", m.sets.size());
    std::size_t bytes = sizeof(m.generation) + sizeof(std::uint32_t);
    for (const auto& s : m.sets) bytes += weight_set_record_bytes(s);
    ByteWriter w;
    w.reserve(bytes);  // one allocation per publish
    w.put(m.generation);
    w.put(static_cast<std::uint32_t>(m.sets.size()));
    for (const auto& s : m.sets) encode_weight_set(s, w.bytes());
    return encode_frame(MessageType::Weights, w.bytes());
}

std::vector<std::uint8_t> encode_not_modified(std::uint64_t generation) {
    return u64_frame(MessageType::NotModified, generation);
}

std::vector<std::uint8_t> encode(const ErrorMessage& m) {
    return json_frame(MessageType::Error,
                      {{"code", m.code}, {"reason", m.reason}, {"fatal", m.fatal}});
}

std::vector<std::uint8_t> encode(const VolumeRequest& m) {
    ByteWriter w;
    w.put(m.hash);
    w.put(m.offset);
    w.put(m.length);
    return encode_frame(MessageType::VolumeRequest, w.bytes());
}

std::array<std::uint8_t, kVolumeChunkHeaderBytes> encode_chunk_fields(const VolumeChunk& m) {
    std::array<std::uint8_t, kVolumeChunkHeaderBytes> out;
    std::memcpy(out.data(), &m.hash, 8);
    std::memcpy(out.data() + 8, &m.offset, 8);
    std::memcpy(out.data() + 16, &m.total, 8);
    return out;
}

std::uint32_t volume_chunk_crc(const VolumeChunk& m) {
    const auto fields = encode_chunk_fields(m);
    std::uint32_t crc = crc32(fields);
    // zlib's crc32_combine would avoid the second pass; continuing the running CRC is simpler.
    return crc32_continue(crc, m.bytes);
}

std::vector<std::uint8_t> encode(const VolumeChunk& m) {
    const auto fields = encode_chunk_fields(m);
    std::vector<std::uint8_t> payload(fields.begin(), fields.end());
    payload.insert(payload.end(), m.bytes.begin(), m.bytes.end());
    return encode_frame(MessageType::VolumeChunk, payload);
}

Hello decode_hello(const Frame& f) {
    return from_json_payload(f, MessageType::Hello, [](const nlohmann::json& j) {
        Hello h;
        h.client = j.at("client").get<std::string>();
        h.token = j.value("token", std::string());
        return h;
    });
}

Welcome decode_welcome(const Frame& f) {
    return from_json_payload(f, MessageType::Hello, [](const nlohmann::json& j) {
        Welcome w;
        w.server = j.at("server").get<std::string>();
        w.token_required = j.at("token_required").get<bool>();
        return w;
    });
}

Scene decode_scene(const Frame& f) {
    if (f.payload.size() > kMaxSceneBytes)
        throw ProtocolError(ErrorCode::BadPayload,
                            "SCENE payload of " + std::to_string(f.payload.size()) +
                                " bytes exceeds the maximum of " + std::to_string(kMaxSceneBytes));
    return from_json_payload(f, MessageType::Scene, [](const nlohmann::json& j) {
        const auto materials = j.find("materials");
        if (materials != j.end() && materials->is_array())  // before any material is built
            check_material_count("SCENE", materials->size());
        return j.get<Scene>();
    });
}

std::uint64_t decode_get_weights(const Frame& f) {
    return u64_payload(f, MessageType::GetWeights);
}

WeightsMessage decode_weights(const Frame& f) {
    expect_type(f, MessageType::Weights);
    ByteReader r(f.payload, "WEIGHTS");
    WeightsMessage m;
    m.generation = r.get<std::uint64_t>();
    const auto count = r.get<std::uint32_t>();
    check_material_count("WEIGHTS", count);
    auto records = r.take(r.remaining());
    for (std::uint32_t i = 0; i < count; ++i) m.sets.push_back(read_weight_set(records));
    if (!records.empty())
        throw ProtocolError(
            ErrorCode::BadPayload,
            "WEIGHTS payload has " + std::to_string(records.size()) + " bytes left over");
    return m;
}

std::uint64_t decode_not_modified(const Frame& f) {
    return u64_payload(f, MessageType::NotModified);
}

ErrorMessage decode_error(const Frame& f) {
    return from_json_payload(f, MessageType::Error, [](const nlohmann::json& j) {
        ErrorMessage e;
        e.code = j.at("code").get<std::string>();
        e.reason = j.at("reason").get<std::string>();
        e.fatal = j.value("fatal", true);
        return e;
    });
}

VolumeRequest decode_volume_request(const Frame& f) {
    expect_type(f, MessageType::VolumeRequest);
    ByteReader r(f.payload, "VOLUME_REQUEST");
    VolumeRequest m;
    m.hash = r.get<std::uint64_t>();
    m.offset = r.get<std::uint64_t>();
    m.length = r.get<std::uint64_t>();
    r.expect_end();
    return m;
}

VolumeChunk decode_volume_chunk(const Frame& f) {
    expect_type(f, MessageType::VolumeChunk);
    ByteReader r(f.payload, "VOLUME_CHUNK");
    VolumeChunk m;
    m.hash = r.get<std::uint64_t>();
    m.offset = r.get<std::uint64_t>();
    m.total = r.get<std::uint64_t>();
    m.bytes = r.take(r.remaining());
    if (m.offset > m.total || m.bytes.size() > m.total - m.offset)
        throw ProtocolError(ErrorCode::BadPayload,
                            "VOLUME_CHUNK: bytes " + std::to_string(m.offset) + "+" +
                                std::to_string(m.bytes.size()) + " lie outside a volume of " +
                                std::to_string(m.total) + " bytes");
    return m;
}

}  // namespace volpaint::protocol
