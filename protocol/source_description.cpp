#include "protocol/source_description.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "common/base/json_limits.h"
#include "common/volume/volume_hash.h"
#include "protocol/messages.h"

namespace volpaint::protocol {

namespace {

constexpr std::int64_t kMaxAxis = 1 << 16;
constexpr int kMaxBrickEdge = 256;

bool storable(DataType t) {
    return t == DataType::UInt8 || t == DataType::Int8 || t == DataType::Int16 ||
           t == DataType::UInt16 || t == DataType::Float32 || t == DataType::RGB24;
}

std::int64_t whole_in_range(const nlohmann::json& v, const char* what, std::int64_t lo,
                            std::int64_t hi) {
    if (!v.is_number_integer() || (v.is_number_unsigned() && v.get<std::uint64_t>() > 1u << 31) ||
        v.get<std::int64_t>() < lo || v.get<std::int64_t>() > hi)
        throw std::invalid_argument(std::string(what) + " " + v.dump() + " is not a whole number " +
                                    std::to_string(lo) + ".." + std::to_string(hi));
    return v.get<std::int64_t>();
}

std::array<std::int64_t, 3> triple(const nlohmann::json& j, const char* what, std::int64_t lo,
                                   std::int64_t hi) {
    if (!j.is_array() || j.size() != 3)
        throw std::invalid_argument(std::string(what) + " must be 3 numbers");
    return {whole_in_range(j[0], what, lo, hi), whole_in_range(j[1], what, lo, hi),
            whole_in_range(j[2], what, lo, hi)};
}

nlohmann::json to_json(const SourceDescription& m) {
    nlohmann::json levels = nlohmann::json::array();
    for (const auto& l : m.layout.levels)
        levels.push_back({{"dims", {l.dims.x, l.dims.y, l.dims.z}},
                          {"factor", {l.factor[0], l.factor[1], l.factor[2]}}});
    const auto& s = m.layout.spacing;
    return {{"id", format_volume_hash(m.id)},
            {"type", to_string(m.layout.type)},
            {"channels", m.layout.channels},
            {"spacing", {s.x, s.y, s.z}},
            {"map", {{"slope", m.layout.map.slope}, {"inter", m.layout.map.inter}}},
            {"brick_edge", m.brick_edge},
            {"levels", levels}};
}

// Every limit a receiver checks, so that a sender never sends what a receiver refuses.
void check(const SourceDescription& m) {
    if (m.empty()) return;
    if (!storable(m.layout.type))
        throw std::invalid_argument("stored type " + to_string(m.layout.type) +
                                    " is not one a brick carries");
    const bool rgb = m.layout.type == DataType::RGB24;
    if ((rgb && m.layout.channels != 3) || (m.layout.channels != 1 && m.layout.channels != 3))
        throw std::invalid_argument(to_string(m.layout.type) + " with " +
                                    std::to_string(m.layout.channels) + " channels");
    if (m.layout.levels.size() > kMaxSourceLevels)
        throw std::invalid_argument(std::to_string(m.layout.levels.size()) + " levels, at most " +
                                    std::to_string(kMaxSourceLevels));
    if (m.brick_edge < 1 || m.brick_edge > kMaxBrickEdge)
        throw std::invalid_argument("brick edge " + std::to_string(m.brick_edge) + " outside 1.." +
                                    std::to_string(kMaxBrickEdge));
    const std::size_t edge = std::size_t(m.brick_edge);
    if (edge * edge * edge * voxel_bytes(m.layout) > kMaxBrickBytes)
        throw std::invalid_argument("bricks of edge " + std::to_string(edge) + " exceed " +
                                    std::to_string(kMaxBrickBytes) + " bytes");
    if (!std::isfinite(m.layout.map.slope) || !std::isfinite(m.layout.map.inter))
        throw std::invalid_argument("the value map is not finite");
    for (std::size_t i = 0; i < m.layout.levels.size(); ++i) {
        const auto& l = m.layout.levels[i];
        for (const std::int64_t d : {l.dims.x, l.dims.y, l.dims.z})
            if (d < 1 || d > kMaxAxis)
                throw std::invalid_argument("level " + std::to_string(i) + " dims " +
                                            to_string(l.dims) + " outside 1.." +
                                            std::to_string(kMaxAxis));
        for (const int f : l.factor)
            if (f < 1 || f > kMaxAxis || (i == 0 && f != 1))
                throw std::invalid_argument("level " + std::to_string(i) + " has factor " +
                                            std::to_string(f));
    }
}

SourceDescription from_json(const nlohmann::json& j) {
    SourceDescription m;
    m.id = parse_volume_hash(j.at("id").get<std::string>());
    const auto& levels = j.at("levels");
    if (!levels.is_array()) throw std::invalid_argument("levels must be an array");
    if (levels.size() > kMaxSourceLevels)  // before any level is built
        throw std::invalid_argument(std::to_string(levels.size()) + " levels, at most " +
                                    std::to_string(kMaxSourceLevels));
    if (levels.empty()) return m;  // no source
    m.layout.type = data_type_from_string(j.at("type").get<std::string>());
    m.layout.channels = int(whole_in_range(j.at("channels"), "channels", 1, 3));
    const auto spacing = j.at("spacing").get<std::array<float, 3>>();
    m.layout.spacing = {spacing[0], spacing[1], spacing[2]};
    m.layout.map = {j.at("map").at("slope").get<float>(), j.at("map").at("inter").get<float>()};
    m.brick_edge = int(whole_in_range(j.at("brick_edge"), "brick edge", 1, kMaxBrickEdge));
    for (const auto& l : levels) {
        const auto dims = triple(l.at("dims"), "level dims", 1, kMaxAxis);
        const auto factor = triple(l.at("factor"), "level factor", 1, kMaxAxis);
        SourceLevel level;
        level.dims = {dims[0], dims[1], dims[2]};
        level.factor = {int(factor[0]), int(factor[1]), int(factor[2])};
        level.chunk = {m.brick_edge, m.brick_edge, m.brick_edge};
        m.layout.levels.push_back(level);
    }
    check(m);
    return m;
}

}  // namespace

std::size_t SourceDescription::brick_bytes(int level, std::uint64_t index) const {
    const BrickGrid g = grid(level);
    return std::size_t(g.box(g.unlinear(std::int64_t(index))).count()) * voxel_bytes(layout);
}

std::vector<std::uint8_t> encode(const SourceDescription& m) {
    try {
        check(m);
    } catch (const std::invalid_argument& e) {
        throw ProtocolError(ErrorCode::BadPayload, std::string("SOURCE: ") + e.what());
    }
    const std::string text = to_json(m).dump();
    return encode_frame(MessageType::Source,
                        std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

SourceDescription decode_source(const Frame& f) {
    if (f.type != MessageType::Source)
        throw ProtocolError(ErrorCode::BadPayload,
                            "expected a SOURCE frame, got " + to_string(f.type));
    if (f.payload.size() > kMaxSceneBytes)
        throw ProtocolError(ErrorCode::BadPayload,
                            "SOURCE payload of " + std::to_string(f.payload.size()) +
                                " bytes exceeds " + std::to_string(kMaxSceneBytes));
    if (json_nesting_depth(f.payload) > kMaxJsonDepth)
        throw ProtocolError(ErrorCode::BadPayload, "SOURCE payload nests JSON too deep");
    try {
        const auto j = nlohmann::json::parse(f.payload.begin(), f.payload.end());
        if (!j.is_object()) throw std::invalid_argument("not a JSON object");
        return from_json(j);
    } catch (const std::exception& e) {
        throw ProtocolError(ErrorCode::BadPayload, std::string("SOURCE is not valid: ") + e.what());
    }
}

}  // namespace volpaint::protocol
