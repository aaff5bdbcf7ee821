#include "protocol/scene.h"

#include <algorithm>
#include <set>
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

int baked_material_count(const Scene& scene) {
    const bool has_live = std::any_of(scene.materials.begin(), scene.materials.end(),
                                      [](const MaterialInfo& m) { return !m.frozen; });
    return int(scene.materials.size()) - (has_live ? 1 : 0);
}

std::string scene_limit_violation(const Scene& scene, const SceneLimits& limits) {
    const int baked = baked_material_count(scene);
    if (limits.max_baked > 0 && baked > limits.max_baked)
        return "SCENE has " + std::to_string(baked) +
               " materials to bake, this renderer bakes at most " +
               std::to_string(limits.max_baked);
    return {};
}

namespace {
// A dimension as the exact integer it must be: 1.5 is not silently truncated to 1, and 1e300 is
// named as written instead of as the number a conversion overflowed to.
std::int64_t read_dimension(const nlohmann::json& d) {
    constexpr std::int64_t kMaxAxis = 1 << 16;
    if (!d.is_number_integer())
        throw std::invalid_argument("scene: volume dimension " + d.dump() +
                                    " is not a whole number");
    if (d.is_number_unsigned() ? d.get<std::uint64_t>() > std::uint64_t(kMaxAxis)
                               : (d.get<std::int64_t>() < 0 || d.get<std::int64_t>() > kMaxAxis))
        throw std::invalid_argument("scene: volume dimension " + d.dump() + " out of range 0.." +
                                    std::to_string(kMaxAxis));
    return d.get<std::int64_t>();
}
}  // namespace

void to_json(nlohmann::json& j, const VolumeIdentity& v) {
    j = nlohmann::json{{"dims", {v.dims.x, v.dims.y, v.dims.z}},
                       {"spacing", {v.spacing.x, v.spacing.y, v.spacing.z}},
                       {"channels", v.channels},
                       {"datatype", v.datatype},
                       {"hash", format_volume_hash(v.hash)}};
}

void from_json(const nlohmann::json& j, VolumeIdentity& v) {
    const auto& dims_json = j.at("dims");
    if (!dims_json.is_array() || dims_json.size() != 3)
        throw std::invalid_argument("scene: volume dims must be 3 numbers");
    const std::array<std::int64_t, 3> dims = {
        read_dimension(dims_json[0]), read_dimension(dims_json[1]), read_dimension(dims_json[2])};
    const auto spacing = j.at("spacing").get<std::array<float, 3>>();
    v.dims = {dims[0], dims[1], dims[2]};
    v.spacing = {spacing[0], spacing[1], spacing[2]};
    v.channels = j.at("channels").get<int>();
    v.datatype = j.at("datatype").get<std::string>();
    v.hash = parse_volume_hash(j.at("hash").get<std::string>());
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
    // Weights find their material by id: two materials with one id would share one network.
    std::set<std::uint32_t> ids;
    for (const auto& m : s.materials)
        if (!ids.insert(m.id).second)
            throw std::invalid_argument("scene: material id " + std::to_string(m.id) +
                                        " appears twice");
}

}  // namespace volpaint::protocol
