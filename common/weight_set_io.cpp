#include "common/weight_set_io.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace volpaint {

namespace {
constexpr const char* kFormat = "volpaint-weights/1";

nlohmann::json to_json_value(const WeightSet& w) {
    return {{"material_id", w.material_id},
            {"version", w.version},
            {"inputs", w.inputs},
            {"hidden", w.hidden},
            {"w1", w.w1},
            {"b1", w.b1},
            {"w2", w.w2},
            {"b2", w.b2}};
}

WeightSet weight_set_from(const nlohmann::json& j, std::size_t index) {
    const std::string where = "weight set " + std::to_string(index);
    WeightSet w;
    try {
        w.material_id = j.at("material_id").get<std::uint32_t>();
        w.version = j.at("version").get<std::uint64_t>();
        w.inputs = j.at("inputs").get<int>();
        w.hidden = j.at("hidden").get<int>();
        w.w1 = j.at("w1").get<std::vector<float>>();
        w.b1 = j.at("b1").get<std::vector<float>>();
        w.w2 = j.at("w2").get<std::vector<float>>();
        w.b2 = j.at("b2").get<float>();
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(where + ": " + e.what());
    }
    if (!w.shape_ok())
        throw std::runtime_error(where + ": arrays do not fit " + std::to_string(w.inputs) +
                                 " inputs x " + std::to_string(w.hidden) + " hidden units");
    const auto finite = [](const std::vector<float>& v) {
        for (float x : v)
            if (!std::isfinite(x)) return false;
        return true;
    };
    if (!finite(w.w1) || !finite(w.b1) || !finite(w.w2) || !std::isfinite(w.b2))
        throw std::runtime_error(where + ": non-finite weight");
    return w;
}
}  // namespace

void save_weights_json(const std::string& path, const std::vector<WeightSet>& weight_sets,
                       const std::optional<FeatureSpec>& spec,
                       const std::vector<MaterialStyle>& styles) {
    nlohmann::json j{{"format", kFormat}, {"weight_sets", nlohmann::json::array()}};
    if (spec) j["spec"] = *spec;
    if (!styles.empty()) j["materials"] = styles;
    for (const auto& w : weight_sets) j["weight_sets"].push_back(to_json_value(w));
    std::ofstream out(path);
    if (!out) throw std::runtime_error(path + ": cannot open for writing");
    out << j.dump(1) << "\n";
    if (!out) throw std::runtime_error(path + ": write failed");
}

WeightFile load_weights_json(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open weight file");
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(path + ": not JSON: " + e.what());
    }
    try {
        if (!j.is_object() || j.value("format", "") != kFormat)
            throw std::runtime_error(std::string("not a ") + kFormat + " file");
        WeightFile file;
        if (j.contains("spec")) file.spec = j["spec"].get<FeatureSpec>();
        if (j.contains("materials")) file.styles = j["materials"].get<std::vector<MaterialStyle>>();
        const auto& sets = j.at("weight_sets");
        if (!sets.is_array()) throw std::runtime_error("weight_sets is not a list");
        for (std::size_t i = 0; i < sets.size(); ++i) {
            file.weight_sets.push_back(weight_set_from(sets[i], i));
            if (file.spec && file.weight_sets.back().inputs != file.spec->input_count())
                throw std::runtime_error("weight set " + std::to_string(i) + " has " +
                                         std::to_string(file.weight_sets.back().inputs) +
                                         " inputs, the spec has " +
                                         std::to_string(file.spec->input_count()));
        }
        return file;
    } catch (const std::exception& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
}

}  // namespace volpaint
