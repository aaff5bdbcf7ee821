#include "protocol/scene.h"

#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/learning/weight_set.h"
#include "common/volume/volume_hash.h"

namespace volpaint::protocol {

VolumeIdentity identify_volume(const Volume& volume) {
    VolumeIdentity id;
    id.dims = volume.dims();
    id.spacing = volume.spacing();
    id.channels = volume.channels();
    id.datatype = to_string(volume.source.datatype);
    id.hash = volume_hash(volume);
    return id;
}

SceneChange compare_scenes(const Scene& before, const Scene& after) {
    return {.volume = !(before.volume == after.volume),
            .spec = !(before.spec == after.spec),
            .materials = before.materials != after.materials};
}

void to_json(nlohmann::json& j, const VolumeIdentity& v) {
    j = nlohmann::json{{"dims", {v.dims.x, v.dims.y, v.dims.z}},
                       {"spacing", {v.spacing.x, v.spacing.y, v.spacing.z}},
                       {"channels", v.channels},
                       {"datatype", v.datatype},
                       {"hash", format_volume_hash(v.hash)}};
}

void from_json(const nlohmann::json& j, VolumeIdentity& v) {
    const auto dims = j.at("dims").get<std::array<std::int64_t, 3>>();
    const auto spacing = j.at("spacing").get<std::array<float, 3>>();
    v.dims = {dims[0], dims[1], dims[2]};
    v.spacing = {spacing[0], spacing[1], spacing[2]};
    v.channels = j.at("channels").get<int>();
    v.datatype = j.at("datatype").get<std::string>();
    v.hash = parse_volume_hash(j.at("hash").get<std::string>());
    constexpr std::int64_t kMaxAxis = 1 << 16;
    for (auto d : dims)
        if (d < 0 || d > kMaxAxis)
            throw std::invalid_argument("scene: volume dimension " + std::to_string(d) +
                                        " out of range");
    if (v.channels != 1 && v.channels != 3)
        throw std::invalid_argument("scene: volume channels must be 1 or 3, got " +
                                    std::to_string(v.channels));
}

void to_json(nlohmann::json& j, const MaterialInfo& m) {
    j = m.style;
    j["id"] = m.id;
    j["frozen"] = m.frozen;
    j["hidden"] = m.hidden;
}

void from_json(const nlohmann::json& j, MaterialInfo& m) {
    m.id = j.at("id").get<std::uint32_t>();
    m.style = j.get<MaterialStyle>();
    m.frozen = j.at("frozen").get<bool>();
    m.hidden = j.at("hidden").get<int>();
    if (m.hidden < 1 || m.hidden > kMaxWeightSetHidden)
        throw std::invalid_argument("scene: material " + std::to_string(m.id) +
                                    " has hidden unit count " + std::to_string(m.hidden));
}

void to_json(nlohmann::json& j, const Scene& s) {
    j = nlohmann::json{
        {"version", s.version}, {"volume", s.volume}, {"spec", s.spec}, {"materials", s.materials}};
}

void from_json(const nlohmann::json& j, Scene& s) {
    s.version = j.at("version").get<std::uint64_t>();
    s.volume = j.at("volume").get<VolumeIdentity>();
    s.spec = j.at("spec").get<FeatureSpec>();
    s.materials = j.at("materials").get<std::vector<MaterialInfo>>();
}

}  // namespace volpaint::protocol
