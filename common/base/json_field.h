#pragma once
// Reading named fields of a JSON document so that every failure names the field: nlohmann's own
// type errors ("type must be number, but is string") do not say which field, and a file or
// message that fails to load should. nlohmann's JSON_DIAGNOSTICS would add a JSON pointer to its
// own type and missing-key errors ("(/materials/1/opacity) type must be number"), but not to the
// refusals of our from_json checks (a ramp with lo above hi), which json_section prefixes with
// their path here; and it costs every value of every document a parent pointer, on the wire's
// 16 MiB limit as well. So these stay.
#include <stdexcept>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

namespace volpaint {

// j[key] as T. Throws std::invalid_argument naming the key when it is missing or does not convert
// (including a nested from_json that refuses the value).
template <typename T>
T json_field(const nlohmann::json& j, const char* key) {
    if (!j.is_object())
        throw std::invalid_argument(std::string("expected an object holding '") + key + "', got " +
                                    j.type_name());
    const auto it = j.find(key);
    if (it == j.end()) throw std::invalid_argument(std::string("missing field '") + key + "'");
    try {
        return it->template get<T>();
    } catch (const std::exception& e) {
        throw std::invalid_argument(std::string("field '") + key + "': " + e.what());
    }
}

// As json_field, but an absent key reads as `fallback`: for fields newer than some of the files
// that are read.
template <typename T>
T json_field_or(const nlohmann::json& j, const char* key, T fallback) {
    if (j.is_object() && !j.contains(key)) return fallback;
    return json_field<T>(j, key);
}

// Runs read(); whatever it throws is rethrown as std::invalid_argument prefixed by `where`, so a
// fault deep in a document names its path ("materials[1]: field 'opacity': ...").
template <typename Read>
auto json_section(const std::string& where, Read&& read) {
    try {
        return std::forward<Read>(read)();
    } catch (const std::exception& e) {
        throw std::invalid_argument(where + ": " + e.what());
    }
}

}  // namespace volpaint
