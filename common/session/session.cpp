#include "common/session/session.h"

#include <cstring>
#include <fstream>

#include <zlib.h>
#include <nlohmann/json.hpp>

#include "common/base/byte_order.h"
#include "common/base/file_bytes.h"
#include "common/base/json_field.h"
#include "common/base/json_limits.h"
#include "common/base/regular_file.h"
#include "common/base/volume_error.h"
#include "common/paint/paint_limits.h"

namespace volpaint {

namespace {

constexpr char kMagic[8] = {'V', 'P', 'S', 'E', 'S', 'S', '0', '1'};
constexpr std::size_t kHeaderBytes = 8 + 8 + 8 + 4;
constexpr std::uint64_t kMaxSessionBytes = 1ull << 30;
// The JSON document: kMaxStrokes strokes (common/paint/paint_limits.h) of at most about 90 bytes
// each and their undo groups fit in 13 MiB; parsing 16 MiB costs at most a few hundred MB.
constexpr std::size_t kMaxSessionJsonBytes = 16u << 20;
// Version 1 kept each weight set's shape in the JSON and its floats in the weight block; version
// 2 keeps whole binary records (common/learning/weight_set.h) there; version 3's records end
// with their position box. All three are read.
constexpr const char* kFormatPrefix = "volpaint-session/";
constexpr int kFormatVersion = 3;

int format_version(const std::string& format) {
    for (int version = 1; version <= kFormatVersion; ++version)
        if (format == kFormatPrefix + std::to_string(version)) return version;
    throw std::invalid_argument("field 'format': '" + format +
                                "' is not a session format this build reads (" + kFormatPrefix +
                                "1 to " + kFormatPrefix + std::to_string(kFormatVersion) + ")");
}

nlohmann::json volume_json(const Session& s) {
    return {{"path", s.volume_path},
            {"hash", s.volume_hash},
            {"dims", {s.dims.x, s.dims.y, s.dims.z}},
            {"channels", s.channels}};
}

void read_volume(const nlohmann::json& v, Session& s) {
    s.volume_path = json_field<std::string>(v, "path");
    s.volume_hash = json_field<std::string>(v, "hash");
    const auto dims = json_field<std::array<std::int64_t, 3>>(v, "dims");
    s.dims = {dims[0], dims[1], dims[2]};
    s.channels = json_field<int>(v, "channels");
}

// Undo groups: action k is strokes[action_ends[k-1], action_ends[k]).
void check_undo_groups(const SessionMaterial& m) {
    for (std::size_t k = 0; k < m.action_ends.size(); ++k)
        if (m.action_ends[k] > m.strokes.size() || (k && m.action_ends[k] < m.action_ends[k - 1]))
            throw std::invalid_argument("field 'action_ends': out of order or past the strokes");
}

nlohmann::json material_json(const SessionMaterial& m, std::vector<std::uint8_t>& block) {
    check_undo_groups(m);
    nlohmann::json j = m.style;  // its keys beside the material's own, as in SCENE
    j["id"] = m.id;
    j["frozen"] = m.frozen;
    j["strokes"] = m.strokes;
    j["action_ends"] = m.action_ends;
    j["weights"] = nullptr;
    if (m.weights) {
        j["weights"] = {{"offset", block.size()}};
        encode_weight_set(*m.weights, block);
    }
    return j;
}

// A version 1 weight set: shape in the JSON, float32 w1, b1, w2, b2 from a float offset.
WeightSet version1_weights(const nlohmann::json& j, std::span<const std::uint8_t> block) {
    WeightSet w;
    w.material_id = json_field<std::uint32_t>(j, "material_id");
    w.version = json_field<std::uint64_t>(j, "version");
    w.inputs = json_field<int>(j, "inputs");
    w.hidden = json_field<int>(j, "hidden");
    if (w.inputs < 1 || w.inputs > kMaxWeightSetInputs || w.hidden < 1 ||
        w.hidden > kMaxWeightSetHidden)
        throw std::invalid_argument("implausible network shape");
    const std::size_t at = json_field<std::size_t>(j, "offset");
    const std::size_t floats = std::size_t(w.hidden) * (w.inputs + 2) + 1;
    if (at > block.size() / 4 || block.size() / 4 - at < floats)
        throw std::invalid_argument("weights run past the weight block");
    std::vector<float> all(floats);
    for (std::size_t i = 0; i < floats; ++i)
        all[i] = load_value<float>(block.data() + 4 * (at + i), host_is_big_endian());
    const auto w1_end = all.begin() + std::ptrdiff_t(w.inputs) * w.hidden;
    w.w1.assign(all.begin(), w1_end);
    w.b1.assign(w1_end, w1_end + w.hidden);
    w.w2.assign(w1_end + w.hidden, w1_end + 2 * w.hidden);
    w.b2 = all.back();
    w.validate();
    return w;
}

std::optional<WeightSet> weights_from(const nlohmann::json& j, int format,
                                      std::span<const std::uint8_t> block) {
    if (j.is_null()) return std::nullopt;
    if (format == 1) return version1_weights(j, block);
    const std::size_t at = json_field<std::size_t>(j, "offset");
    if (at > block.size()) throw std::invalid_argument("offset past the weight block");
    auto record = block.subspan(at);
    return decode_weight_set(
        record, format >= 3 ? WeightRecordLayout::WithBox : WeightRecordLayout::WithoutBox);
}

std::vector<Stroke> strokes_from(const nlohmann::json& j) {
    if (!j.is_array()) throw std::invalid_argument("must be a list");
    std::vector<Stroke> strokes;
    for (std::size_t i = 0; i < j.size(); ++i)
        strokes.push_back(
            json_section("stroke " + std::to_string(i), [&] { return j[i].get<Stroke>(); }));
    return strokes;
}

SessionMaterial material_from(const nlohmann::json& j, int format,
                              std::span<const std::uint8_t> block) {
    SessionMaterial m;
    m.id = json_field<std::uint32_t>(j, "id");
    m.style = j.get<MaterialStyle>();
    m.frozen = json_field<bool>(j, "frozen");
    m.strokes = json_section("field 'strokes'", [&] { return strokes_from(j.at("strokes")); });
    // Sessions written before undo groups were saved lack them; Engine::restore then makes each
    // stroke its own action.
    m.action_ends = json_field_or<std::vector<std::size_t>>(j, "action_ends", {});
    check_undo_groups(m);
    m.weights = json_section("field 'weights'",
                             [&] { return weights_from(j.at("weights"), format, block); });
    return m;
}

// At least one material, at most kMaxMaterials (what a renderer shows:
// common/paint/paint_limits.h).
void check_material_count(std::size_t count) {
    if (count == 0) throw std::invalid_argument("a session has at least one material");
    if (count > kMaxMaterials)
        throw std::invalid_argument("field 'materials': " + std::to_string(count) + " materials; " +
                                    material_limit_reason());
}

// All materials' strokes together, as Engine::paint counts them.
void check_stroke_count(std::size_t count) {
    if (count > kMaxStrokes)
        throw std::invalid_argument(std::to_string(count) + " strokes, more than the " +
                                    std::to_string(kMaxStrokes) + " a session may hold");
}

std::size_t stroke_count(const nlohmann::json& materials) {
    std::size_t count = 0;
    for (const auto& m : materials)
        if (m.is_object() && m.contains("strokes") && m["strokes"].is_array())
            count += m["strokes"].size();
    return count;
}

nlohmann::json document(const Session& s, std::vector<std::uint8_t>& block) {
    check_material_count(s.materials.size());
    std::size_t strokes = 0;
    for (const SessionMaterial& m : s.materials) strokes += m.strokes.size();
    check_stroke_count(strokes);
    nlohmann::json materials = nlohmann::json::array();
    for (std::size_t i = 0; i < s.materials.size(); ++i)
        materials.push_back(json_section("materials[" + std::to_string(i) + "]",
                                         [&] { return material_json(s.materials[i], block); }));
    nlohmann::json j = {{"format", kFormatPrefix + std::to_string(kFormatVersion)},
                        {"volume", volume_json(s)},
                        {"features", s.spec},
                        {"training", s.training},
                        {"version", s.version},
                        {"materials", materials}};
    if (s.view) j["view"] = *s.view;
    return j;
}

Session session_from(const nlohmann::json& j, std::span<const std::uint8_t> block) {
    const int format = format_version(json_field<std::string>(j, "format"));
    Session s;
    json_section("volume", [&] { read_volume(json_field<nlohmann::json>(j, "volume"), s); });
    s.spec = json_field<FeatureSpec>(j, "features");
    s.training = json_field<TrainingOptions>(j, "training");
    s.version = json_field<std::uint64_t>(j, "version");
    const auto materials = json_field<nlohmann::json>(j, "materials");
    if (!materials.is_array()) throw std::invalid_argument("field 'materials': must be a list");
    check_material_count(materials.size());
    check_stroke_count(stroke_count(materials));
    for (std::size_t i = 0; i < materials.size(); ++i)
        s.materials.push_back(json_section("materials[" + std::to_string(i) + "]", [&] {
            return material_from(materials[i], format, block);
        }));
    if (j.contains("view"))  // older sessions and headless ones have none
        s.view = json_section("view", [&] { return j.at("view").get<SessionView>(); });
    return s;
}

}  // namespace

void save_session(const std::string& path, const Session& session) {
    std::vector<std::uint8_t> block;
    std::string json;
    try {
        json = document(session, block).dump();
        if (json.size() > kMaxSessionJsonBytes)
            throw std::invalid_argument("its document of " + std::to_string(json.size()) +
                                        " bytes exceeds the limit of " +
                                        std::to_string(kMaxSessionJsonBytes));
    } catch (const std::invalid_argument& e) {  // refused before the previous file is touched
        throw SessionError(path + ": cannot save: " + e.what());
    }
    std::vector<std::uint8_t> bytes(kHeaderBytes);
    std::memcpy(bytes.data(), kMagic, 8);
    store_value<std::uint64_t>(bytes.data() + 8, json.size(), host_is_big_endian());
    store_value<std::uint64_t>(bytes.data() + 16, block.size(), host_is_big_endian());
    bytes.insert(bytes.end(), json.begin(), json.end());
    bytes.insert(bytes.end(), block.begin(), block.end());
    const auto crc =
        crc32(0, bytes.data() + kHeaderBytes, static_cast<uInt>(bytes.size() - kHeaderBytes));
    store_value<std::uint32_t>(bytes.data() + 24, static_cast<std::uint32_t>(crc),
                               host_is_big_endian());
    try {
        write_file_atomically(path, bytes, false);
    } catch (const VolumeError& e) {
        throw SessionError(e.what());
    }
}

namespace {

// The magic before anything else: a foreign file (a gzip named .vps) is refused from its first
// eight bytes, never read whole or inflated.
bool starts_with_magic(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char head[8] = {};
    return !in || (in.read(head, sizeof head) && std::memcmp(head, kMagic, 8) == 0);
}

}  // namespace

Session load_session(const std::string& path) {
    // A FIFO would block even the magic's eight bytes.
    if (const auto why = not_a_regular_file(path)) throw SessionError(path + ": " + *why);
    if (!starts_with_magic(path))
        throw SessionError(path + ": not a volpaint session file (no VPSESS01 header)");
    std::vector<std::uint8_t> bytes;
    try {
        bytes = read_file_bytes(path, kMaxSessionBytes);
    } catch (const VolumeError& e) {
        throw SessionError(e.what());
    }
    auto fail = [&path](const std::string& why) { return SessionError(path + ": " + why); };
    if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, 8) != 0)
        throw fail("not a volpaint session file (no VPSESS01 header)");
    const bool swap = host_is_big_endian();
    const auto json_bytes = load_value<std::uint64_t>(bytes.data() + 8, swap);
    const auto weight_bytes = load_value<std::uint64_t>(bytes.data() + 16, swap);
    const auto crc = load_value<std::uint32_t>(bytes.data() + 24, swap);
    const std::uint64_t body = bytes.size() - kHeaderBytes;
    if (json_bytes > body || weight_bytes > body - json_bytes || weight_bytes % 4)
        throw fail("truncated: header promises " + std::to_string(json_bytes + weight_bytes) +
                   " bytes, file holds " + std::to_string(body));
    if (json_bytes + weight_bytes != body) throw fail("trailing bytes after the weights");
    if (crc32(0, bytes.data() + kHeaderBytes, static_cast<uInt>(body)) != crc)
        throw fail("CRC mismatch (corrupt file)");
    const auto block = std::span(bytes).subspan(kHeaderBytes + json_bytes);
    const std::string_view text(reinterpret_cast<const char*>(bytes.data()) + kHeaderBytes,
                                json_bytes);
    if (const std::string why = json_limit_violation(text, kMaxSessionJsonBytes); !why.empty())
        throw fail("session document refused: " + why);
    try {
        const auto j = nlohmann::json::parse(text);
        return session_from(j, block);
    } catch (const nlohmann::json::exception& e) {
        throw fail(std::string("bad session document: ") + e.what());
    } catch (const std::invalid_argument& e) {
        throw fail(std::string("bad session document: ") + e.what());
    }
}

}  // namespace volpaint
