#include "common/session/weight_set_io.h"

#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "common/base/json_field.h"
#include "common/base/regular_file.h"

namespace volpaint {

namespace {
constexpr const char* kFormat = "volpaint-weights/1";

nlohmann::json parse_file(const std::string& path) {
    if (const auto why = not_a_regular_file(path)) throw std::runtime_error(path + ": " + *why);
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open weight file");
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(path + ": not JSON: " + e.what());
    }
}

WeightFile weight_file_from(const nlohmann::json& j) {
    if (!j.is_object() || j.value("format", "") != kFormat)
        throw std::runtime_error(std::string("not a ") + kFormat + " file");
    WeightFile file;
    if (j.contains("spec")) file.spec = json_field<FeatureSpec>(j, "spec");
    file.styles = json_field_or<std::vector<MaterialStyle>>(j, "materials", {});
    const auto& sets = j.at("weight_sets");
    if (!sets.is_array()) throw std::runtime_error("weight_sets is not a list");
    for (std::size_t i = 0; i < sets.size(); ++i) {
        const std::string where = "weight set " + std::to_string(i);
        file.weight_sets.push_back(json_section(where, [&] { return sets[i].get<WeightSet>(); }));
        const int inputs = file.weight_sets.back().inputs;
        if (file.spec && inputs != file.spec->input_count())
            throw std::runtime_error(where + " has " + std::to_string(inputs) +
                                     " inputs, the spec has " +
                                     std::to_string(file.spec->input_count()));
    }
    return file;
}
}  // namespace

void save_weights_json(const std::string& path, const std::vector<WeightSet>& weight_sets,
                       const std::optional<FeatureSpec>& spec,
                       const std::vector<MaterialStyle>& styles) {
    for (const auto& w : weight_sets) w.validate();  // never write a file load would refuse
    nlohmann::json j{{"format", kFormat}, {"weight_sets", weight_sets}};
    if (spec) j["spec"] = *spec;
    if (!styles.empty()) j["materials"] = styles;
    std::ofstream out(path);
    if (!out) throw std::runtime_error(path + ": cannot open for writing");
    out << j.dump(1) << "\n";
    if (!out) throw std::runtime_error(path + ": write failed");
}

WeightFile load_weights_json(const std::string& path) {
    const nlohmann::json j = parse_file(path);
    try {
        return weight_file_from(j);
    } catch (const std::exception& e) {
        throw std::runtime_error(path + ": " + e.what());
    }
}

}  // namespace volpaint
