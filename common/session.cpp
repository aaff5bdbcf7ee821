#include "common/session.h"

#include <cstring>

#include <zlib.h>
#include <nlohmann/json.hpp>

#include "common/byte_order.h"
#include "common/file_bytes.h"
#include "common/optimiser.h"
#include "common/volume_error.h"

namespace volpaint {

namespace {

constexpr char kMagic[8] = {'V', 'P', 'S', 'E', 'S', 'S', '0', '1'};
constexpr std::size_t kHeaderBytes = 8 + 8 + 8 + 4;
constexpr std::uint64_t kMaxSessionBytes = 1ull << 30;

std::string paint_name(Paint p) {
    switch (p) {
        case Paint::Material:
            return "material";
        case Paint::Background:
            return "background";
        case Paint::None:
            return "erase";
    }
    return "erase";
}

Paint paint_from_name(const std::string& name) {
    if (name == "material") return Paint::Material;
    if (name == "background") return Paint::Background;
    if (name == "erase") return Paint::None;
    throw std::invalid_argument("unknown paint '" + name + "'");
}

nlohmann::json stroke_json(const Stroke& s) {
    return {{"axis", s.axis},
            {"center", s.center},
            {"radius", s.radius},
            {"paint", paint_name(s.paint)}};
}

Stroke stroke_from_json(const nlohmann::json& j) {
    Stroke s;
    s.axis = j.at("axis").get<int>();
    s.center = j.at("center").get<std::array<std::int64_t, 3>>();
    s.radius = j.at("radius").get<double>();
    s.paint = paint_from_name(j.at("paint").get<std::string>());
    if (s.axis < 0 || s.axis > 2) throw std::invalid_argument("stroke axis must be 0, 1 or 2");
    return s;
}

void append_floats(std::vector<float>& blob, const std::vector<float>& v) {
    blob.insert(blob.end(), v.begin(), v.end());
}

nlohmann::json weights_json(const WeightSet& w, std::vector<float>& blob) {
    const std::size_t offset = blob.size();
    append_floats(blob, w.w1);
    append_floats(blob, w.b1);
    append_floats(blob, w.w2);
    blob.push_back(w.b2);
    return {{"material_id", w.material_id},
            {"version", w.version},
            {"inputs", w.inputs},
            {"hidden", w.hidden},
            {"offset", offset}};
}

std::vector<float> take_floats(const std::vector<float>& blob, std::size_t& at, std::size_t n) {
    if (at > blob.size() || blob.size() - at < n)
        throw std::invalid_argument("weights run past the weight block");
    std::vector<float> out(blob.begin() + static_cast<std::ptrdiff_t>(at),
                           blob.begin() + static_cast<std::ptrdiff_t>(at + n));
    at += n;
    return out;
}

WeightSet weights_from_json(const nlohmann::json& j, const std::vector<float>& blob) {
    WeightSet w;
    w.material_id = j.at("material_id").get<std::uint32_t>();
    w.version = j.at("version").get<std::uint64_t>();
    w.inputs = j.at("inputs").get<int>();
    w.hidden = j.at("hidden").get<int>();
    if (w.inputs < 1 || w.inputs > 4096 || w.hidden < 1 || w.hidden > 4096)
        throw std::invalid_argument("implausible network shape");
    std::size_t at = j.at("offset").get<std::size_t>();
    w.w1 = take_floats(blob, at, std::size_t(w.inputs) * w.hidden);
    w.b1 = take_floats(blob, at, std::size_t(w.hidden));
    w.w2 = take_floats(blob, at, std::size_t(w.hidden));
    w.b2 = take_floats(blob, at, 1)[0];
    return w;
}

nlohmann::json document(const Session& s, std::vector<float>& blob) {
    nlohmann::json materials = nlohmann::json::array();
    for (const auto& m : s.materials) {
        nlohmann::json strokes = nlohmann::json::array();
        for (const auto& st : m.strokes) strokes.push_back(stroke_json(st));
        nlohmann::json jm = {
            {"id", m.id},
            {"name", m.style.name},
            {"colour", m.style.colour},
            {"opacity", m.style.opacity},
            {"frozen", m.frozen},
            {"strokes", strokes},
            {"weights", m.weights ? weights_json(*m.weights, blob) : nlohmann::json()}};
        jm["network"] = {{"offset", blob.size()}, {"count", m.network_parameters.size()}};
        append_floats(blob, m.network_parameters);
        materials.push_back(std::move(jm));
    }
    const TrainingOptions& t = s.training;
    return {{"format", "volpaint-session/1"},
            {"volume",
             {{"path", s.volume_path},
              {"hash", s.volume_hash},
              {"dims", {s.dims.x, s.dims.y, s.dims.z}},
              {"channels", s.channels}}},
            {"features", s.spec},
            {"training",
             {{"hidden", t.hidden},
              {"optimiser", to_string(t.optimiser)},
              {"learning_rate", t.learning_rate},
              {"momentum", t.momentum},
              {"batch_size", t.batch_size},
              {"class_balance", t.class_balance},
              {"weight_decay", t.weight_decay},
              {"input_noise", t.input_noise},
              {"seed", t.seed}}},
            {"version", s.version},
            {"materials", materials}};
}

Session session_from(const nlohmann::json& j, const std::vector<float>& blob) {
    if (j.at("format").get<std::string>() != "volpaint-session/1")
        throw std::invalid_argument("unknown session format");
    Session s;
    const auto& v = j.at("volume");
    s.volume_path = v.at("path").get<std::string>();
    s.volume_hash = v.at("hash").get<std::string>();
    const auto dims = v.at("dims").get<std::array<std::int64_t, 3>>();
    s.dims = {dims[0], dims[1], dims[2]};
    s.channels = v.at("channels").get<int>();
    s.spec = j.at("features").get<FeatureSpec>();
    const auto& t = j.at("training");
    s.training.hidden = t.at("hidden").get<int>();
    s.training.optimiser = optimiser_from_string(t.at("optimiser").get<std::string>());
    s.training.learning_rate = t.at("learning_rate").get<float>();
    s.training.momentum = t.at("momentum").get<float>();
    s.training.batch_size = t.at("batch_size").get<int>();
    s.training.class_balance = t.at("class_balance").get<bool>();
    s.training.weight_decay = t.at("weight_decay").get<float>();
    s.training.input_noise = t.at("input_noise").get<float>();
    s.training.seed = t.at("seed").get<std::uint64_t>();
    s.version = j.at("version").get<std::uint64_t>();
    for (const auto& jm : j.at("materials")) {
        SessionMaterial m;
        m.id = jm.at("id").get<std::uint32_t>();
        m.style = {jm.at("name").get<std::string>(), jm.at("colour").get<std::array<float, 3>>(),
                   jm.at("opacity").get<float>()};
        m.frozen = jm.at("frozen").get<bool>();
        for (const auto& st : jm.at("strokes")) m.strokes.push_back(stroke_from_json(st));
        m.action_ends = jm.value("action_ends", std::vector<std::size_t>{});
        for (std::size_t k = 0; k < m.action_ends.size(); ++k)
            if (m.action_ends[k] > m.strokes.size() ||
                (k && m.action_ends[k] < m.action_ends[k - 1]))
                throw std::invalid_argument("action_ends out of order or past the strokes");
        if (!jm.at("weights").is_null()) m.weights = weights_from_json(jm.at("weights"), blob);
        std::size_t at = jm.at("network").at("offset").get<std::size_t>();
        m.network_parameters =
            take_floats(blob, at, jm.at("network").at("count").get<std::size_t>());
        s.materials.push_back(std::move(m));
    }
    if (s.materials.empty()) throw std::invalid_argument("a session has at least one material");
    return s;
}

}  // namespace

void save_session(const std::string& path, const Session& session) {
    std::vector<float> blob;
    const std::string json = document(session, blob).dump();
    std::vector<std::uint8_t> bytes(kHeaderBytes + json.size() + blob.size() * 4);
    std::memcpy(bytes.data(), kMagic, 8);
    store_value<std::uint64_t>(bytes.data() + 8, json.size(), host_is_big_endian());
    store_value<std::uint64_t>(bytes.data() + 16, blob.size() * 4, host_is_big_endian());
    std::memcpy(bytes.data() + kHeaderBytes, json.data(), json.size());
    std::uint8_t* w = bytes.data() + kHeaderBytes + json.size();
    for (std::size_t i = 0; i < blob.size(); ++i)
        store_value<float>(w + 4 * i, blob[i], host_is_big_endian());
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

Session load_session(const std::string& path) {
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
    std::vector<float> blob(weight_bytes / 4);
    const std::uint8_t* w = bytes.data() + kHeaderBytes + json_bytes;
    for (std::size_t i = 0; i < blob.size(); ++i) blob[i] = load_value<float>(w + 4 * i, swap);
    try {
        const auto j = nlohmann::json::parse(
            bytes.begin() + kHeaderBytes,
            bytes.begin() + static_cast<std::ptrdiff_t>(kHeaderBytes + json_bytes));
        return session_from(j, blob);
    } catch (const nlohmann::json::exception& e) {
        throw fail(std::string("bad session document: ") + e.what());
    } catch (const std::invalid_argument& e) {
        throw fail(std::string("bad session document: ") + e.what());
    }
}

}  // namespace volpaint
