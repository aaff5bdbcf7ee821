#pragma once
// Static GLSL lives in renderer/shaders/*.glsl, embedded at build time (embed_shaders.cmake) as
// ShaderTemplate constants in the generated header embedded_shaders.h. A line holding nothing but
// a marker `//VP::Name` is a slot, replaced by code generated per scene. A shader template
// begins with the slot `//VP::Version`, which the composer fills with the one #version line
// (gl_version.h), so no shader can state another version.
#include <functional>
#include <map>
#include <string>
#include <string_view>

namespace volpaint {

struct ShaderTemplate {
    std::string_view file;  // the name under renderer/shaders/, for error messages
    std::string_view text;
};

// Slot name (without //VP::) -> the code that replaces its line; "" removes the line.
using ShaderSlots = std::map<std::string, std::string, std::less<>>;

// Throws std::logic_error naming the file, the slot and its line when the template's first line
// is not //VP::Version, a slot has no code in `slots` or appears twice, `slots` names a slot the
// template lacks, a marker does not stand alone on its line, or one is left in the result.
std::string compose_shader(const ShaderTemplate& shader, const ShaderSlots& slots);

}  // namespace volpaint
