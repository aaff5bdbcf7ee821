#include "renderer/shader_composer.h"

#include <cctype>
#include <sstream>
#include <stdexcept>

#include "renderer/gl_version.h"

namespace volpaint {

namespace {
constexpr std::string_view kMarker = "//VP::";
constexpr std::string_view kVersionSlot = "Version";

template <class... Parts>
[[noreturn]] void fail(const ShaderTemplate& shader, const Parts&... parts) {
    std::ostringstream s;
    s << "shader " << shader.file << ": ";
    (s << ... << parts);
    throw std::logic_error(s.str());
}

std::string_view trimmed(std::string_view line) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string_view::npos) return {};
    return line.substr(first, line.find_last_not_of(" \t\r") - first + 1);
}

bool is_slot_name(std::string_view name) {
    if (name.empty() || !std::isalpha(static_cast<unsigned char>(name[0]))) return false;
    for (const char c : name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
    return true;
}

// The slot a line marks, or "" for an ordinary line; throws for a marker that is not a slot.
std::string_view slot_of(const ShaderTemplate& shader, std::string_view line, int number) {
    if (line.find(kMarker) == std::string_view::npos) return {};
    const std::string_view t = trimmed(line);
    const std::string_view name = t.substr(std::min(t.size(), kMarker.size()));
    if (!t.starts_with(kMarker) || !is_slot_name(name))
        fail(shader, "line ", number, " has a slot marker that does not stand alone: ", t);
    return name;
}

void append_code(std::string& out, const std::string& code) {
    out += code;
    if (!code.empty() && code.back() != '\n') out += '\n';
}

// Code passed into a slot must not carry a marker of its own: it would never be filled.
void check_nothing_left(const ShaderTemplate& shader, const std::string& result) {
    const auto at = result.find(kMarker);
    if (at == std::string::npos) return;
    const auto end = result.find('\n', at);
    fail(shader, "slot marker left unreplaced in the composed source: ",
         result.substr(at, end == std::string::npos ? std::string::npos : end - at));
}
}  // namespace

std::string compose_shader(const ShaderTemplate& shader, const ShaderSlots& slots) {
    if (slots.contains(kVersionSlot))
        fail(shader, "//VP::Version is filled by the composer, not by the caller");
    if (shader.text.empty()) fail(shader, "the template is empty");
    std::string out;
    std::map<std::string_view, int> seen;  // slot -> line
    std::string_view rest = shader.text;
    for (int number = 1; !rest.empty(); ++number) {
        const auto eol = rest.find('\n');
        const std::string_view line = rest.substr(0, eol);
        rest = eol == std::string_view::npos ? std::string_view() : rest.substr(eol + 1);
        const std::string_view slot = slot_of(shader, line, number);
        if (number == 1 && slot != kVersionSlot)
            fail(shader, "line 1 must be //VP::Version, so that every shader states ",
                 glsl_version_line());
        if (slot.empty()) {
            out.append(line).append(eol == std::string_view::npos ? "" : "\n");
            continue;
        }
        if (const auto [it, fresh] = seen.emplace(slot, number); !fresh)
            fail(shader, "slot //VP::", slot, " appears twice (lines ", it->second, " and ", number,
                 ")");
        if (slot == kVersionSlot) {
            append_code(out, glsl_version_line());
            continue;
        }
        const auto code = slots.find(slot);
        if (code == slots.end())
            fail(shader, "slot //VP::", slot, " (line ", number, ") was given no code");
        append_code(out, code->second);
    }
    for (const auto& [name, code] : slots)
        if (!seen.contains(name)) fail(shader, "has no slot //VP::", name, " to put code in");
    check_nothing_left(shader, out);
    return out;
}

}  // namespace volpaint
