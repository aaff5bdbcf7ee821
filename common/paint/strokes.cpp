#include "common/paint/strokes.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/base/enum_names.h"
#include "common/base/json_limits.h"
#include "common/base/regular_file.h"
#include "common/paint/paint_limits.h"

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

std::int64_t integral(const nlohmann::json& v, const std::string& what) {
    if (v.is_number_integer()) return v.get<std::int64_t>();
    if (v.is_number_float()) {
        const double d = v.get<double>();
        if (std::isfinite(d) && d == std::floor(d) && std::abs(d) < 9e15)
            return static_cast<std::int64_t>(d);
    }
    throw std::invalid_argument(what + " must be an integer, got " + v.dump());
}

namespace {
constexpr EnumName<Paint> kPaintNames[] = {
    {Paint::Material, "material"},
    {Paint::Background, "background"},
    {Paint::None, "erase"},
};
}  // namespace

std::string paint_name(Paint p) {
    return name_of(kPaintNames, p, "erase");
}

Paint paint_from(const nlohmann::json& paint) {
    // "not material" is what the window's button says; files keep writing "background".
    if (paint.is_string() && paint.get<std::string>() == "not material") return Paint::Background;
    const auto named =
        paint.is_string() ? value_named(kPaintNames, paint.get<std::string>()) : std::nullopt;
    if (!named)
        throw std::invalid_argument("'paint' must be " + names_listed(kPaintNames) +
                                    " (or \"not material\"), got " + paint.dump());
    return *named;
}

Stroke parse_stroke(const nlohmann::json& j, const std::string& name, std::size_t index) {
    const std::string where = "stroke " + std::to_string(index) + ": ";
    try {
        const Stroke s = j.get<Stroke>();
        // Erasing is an edit a session records; a script only paints.
        if (s.paint == Paint::None)
            throw std::invalid_argument(
                "'paint' must be \"material\", \"background\" or \"not material\", got " +
                j["paint"].dump());
        return s;
    } catch (const std::invalid_argument& e) {
        fail(name, where + e.what());
    }
}

}  // namespace

void to_json(nlohmann::json& j, const Stroke& stroke) {
    j = nlohmann::json{{"axis", stroke.axis},
                       {"center", stroke.center},
                       {"radius", stroke.radius},
                       {"paint", paint_name(stroke.paint)}};
}

void from_json(const nlohmann::json& j, Stroke& stroke) {
    if (!j.is_object()) throw std::invalid_argument("must be an object");
    for (const char* key : {"axis", "center", "radius", "paint"})
        if (!j.contains(key)) throw std::invalid_argument(std::string("missing '") + key + "'");
    Stroke s;
    const std::int64_t axis = integral(j["axis"], "'axis'");
    if (axis < 0 || axis > 2)
        throw std::invalid_argument("'axis' must be 0, 1 or 2, got " + j["axis"].dump());
    s.axis = static_cast<int>(axis);
    const auto& c = j["center"];
    if (!c.is_array() || c.size() != 3)
        throw std::invalid_argument("'center' must be an array of 3 voxel indices, got " +
                                    c.dump());
    for (int k = 0; k < 3; ++k) s.center[k] = integral(c[k], "'center'");
    const auto& r = j["radius"];
    if (!r.is_number() || !std::isfinite(r.get<double>()) || r.get<double>() < 0)
        throw std::invalid_argument("'radius' must be a non-negative number, got " + r.dump());
    s.radius = r.get<double>();
    s.paint = paint_from(j["paint"]);
    stroke = s;
}

StrokeFile parse_strokes(const std::string& text, const std::string& name) {
    if (const std::string why = json_limit_violation(text, kMaxStrokeFileBytes); !why.empty())
        fail(name, why);
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e400
        fail(name, std::string("not valid JSON: ") + e.what());
    }
    if (!j.is_object()) fail(name, "top level must be a JSON object");
    if (!j.contains("format"))
        fail(name, std::string("missing 'format' (expected \"") + kFormat + "\")");
    if (j["format"] != kFormat)
        fail(name, "unsupported format " + j["format"].dump() + " (expected \"" + kFormat + "\")");
    if (!j.contains("strokes") || !j["strokes"].is_array()) fail(name, "missing 'strokes' array");
    if (j["strokes"].size() > kMaxStrokes)
        fail(name, std::to_string(j["strokes"].size()) + " strokes, more than the " +
                       std::to_string(kMaxStrokes) + " a file may hold");
    StrokeFile f;
    f.volume = optional_string(j, "volume", name);
    f.task = optional_string(j, "task", name);
    f.ground_truth = optional_string(j, "ground_truth", name);
    for (std::size_t i = 0; i < j["strokes"].size(); ++i)
        f.strokes.push_back(parse_stroke(j["strokes"][i], name, i));
    return f;
}

std::int64_t max_stroke_radius(const Dims& dims) {
    return std::max({dims.x, dims.y, dims.z});
}

std::string stroke_problem(const Stroke& stroke, const Dims& dims) {
    if (stroke.axis < 0 || stroke.axis > 2)
        return "axis " + std::to_string(stroke.axis) + " is not 0, 1 or 2";
    if (!std::isfinite(stroke.radius) || stroke.radius < 0)
        return "radius " + std::to_string(stroke.radius) + " is not a non-negative number";
    const std::int64_t limit = max_stroke_radius(dims);
    if (stroke.radius > double(limit)) {
        std::ostringstream why;
        why << "radius " << stroke.radius << " exceeds the limit " << limit
            << " (the volume's largest extent, " << dims.x << " x " << dims.y << " x " << dims.z
            << " voxels)";
        return why.str();
    }
    return "";
}

void check_strokes(const StrokeFile& file, const Dims& dims, const std::string& name) {
    for (std::size_t i = 0; i < file.strokes.size(); ++i)
        if (const std::string why = stroke_problem(file.strokes[i], dims); !why.empty())
            fail(name, "stroke " + std::to_string(i) + ": " + why);
}

std::string read_stroke_text(const std::string& path) {
    // A FIFO would block the read, /dev/zero never end it.
    if (const auto why = not_a_regular_file(path)) fail(path, *why);
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, "cannot open for reading");
    std::string text;
    char chunk[1 << 16];
    while (text.size() <= kMaxStrokeFileBytes && in.read(chunk, sizeof chunk).gcount() > 0)
        text.append(chunk, std::size_t(in.gcount()));
    if (in.bad()) fail(path, "read error");
    if (text.size() > kMaxStrokeFileBytes)  // read no further than a chunk past the limit
        fail(path, "larger than the limit of " + std::to_string(kMaxStrokeFileBytes) + " bytes");
    return text;
}

StrokeFile read_strokes(const std::string& path) {
    return parse_strokes(read_stroke_text(path), path);
}

}  // namespace volpaint
