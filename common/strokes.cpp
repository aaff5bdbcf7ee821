#include "common/strokes.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace volpaint {

namespace {

constexpr const char* kFormat = "volpaint-strokes/1";

[[noreturn]] void fail(const std::string& name, const std::string& reason) {
    throw StrokeError("strokes file '" + name + "': " + reason);
}

std::string optional_string(const nlohmann::json& j, const char* key, const std::string& name) {
    if (!j.contains(key)) return "";
    if (!j[key].is_string()) fail(name, std::string("'") + key + "' must be a string");
    return j[key].get<std::string>();
}

std::int64_t integral(const nlohmann::json& v, const std::string& name, const std::string& what) {
    if (v.is_number_integer()) return v.get<std::int64_t>();
    if (v.is_number_float()) {
        const double d = v.get<double>();
        if (std::isfinite(d) && d == std::floor(d) && std::abs(d) < 9e15)
            return static_cast<std::int64_t>(d);
    }
    fail(name, what + " must be an integer, got " + v.dump());
}

Stroke parse_stroke(const nlohmann::json& j, const std::string& name, std::size_t index) {
    const std::string where = "stroke " + std::to_string(index) + ": ";
    if (!j.is_object()) fail(name, where + "must be an object");
    for (const char* key : {"axis", "center", "radius", "paint"})
        if (!j.contains(key)) fail(name, where + "missing '" + key + "'");
    Stroke s;
    const std::int64_t axis = integral(j["axis"], name, where + "'axis'");
    if (axis < 0 || axis > 2)
        fail(name, where + "'axis' must be 0, 1 or 2, got " + j["axis"].dump());
    s.axis = static_cast<int>(axis);
    const auto& c = j["center"];
    if (!c.is_array() || c.size() != 3)
        fail(name, where + "'center' must be an array of 3 voxel indices, got " + c.dump());
    for (int k = 0; k < 3; ++k) s.center[k] = integral(c[k], name, where + "'center'");
    if (!j["radius"].is_number() || !std::isfinite(j["radius"].get<double>()) ||
        j["radius"].get<double>() < 0)
        fail(name, where + "'radius' must be a non-negative number, got " + j["radius"].dump());
    s.radius = j["radius"].get<double>();
    const auto& paint = j["paint"];
    if (paint == "material")
        s.paint = Paint::Material;
    else if (paint == "background")
        s.paint = Paint::Background;
    else
        fail(name, where + "'paint' must be \"material\" or \"background\", got " + paint.dump());
    return s;
}

}  // namespace

StrokeFile parse_strokes(const std::string& text, const std::string& name) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        fail(name, std::string("not valid JSON: ") + e.what());
    }
    if (!j.is_object()) fail(name, "top level must be a JSON object");
    if (!j.contains("format"))
        fail(name, std::string("missing 'format' (expected \"") + kFormat + "\")");
    if (j["format"] != kFormat)
        fail(name, "unsupported format " + j["format"].dump() + " (expected \"" + kFormat + "\")");
    if (!j.contains("strokes") || !j["strokes"].is_array()) fail(name, "missing 'strokes' array");
    StrokeFile f;
    f.volume = optional_string(j, "volume", name);
    f.task = optional_string(j, "task", name);
    f.ground_truth = optional_string(j, "ground_truth", name);
    for (std::size_t i = 0; i < j["strokes"].size(); ++i)
        f.strokes.push_back(parse_stroke(j["strokes"][i], name, i));
    return f;
}

StrokeFile read_strokes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, "cannot open for reading");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) fail(path, "read error");
    return parse_strokes(text.str(), path);
}

}  // namespace volpaint
