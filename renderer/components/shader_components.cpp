#include "renderer/components/shader_components.h"

namespace volpaint {

std::string ShaderComponents::ray_cast_declarations(const ShaderLayout& l) const {
    return inputs.declarations(l) + live.declarations(l, ShaderMode::RayCast) +
           baked.declarations(l) + transfer.declarations(l);
}

std::string ShaderComponents::slice_declarations(const ShaderLayout& l) const {
    return inputs.declarations(l) + live.declarations(l, ShaderMode::ProbabilitySlice) +
           slice.declaration();
}

void ShaderComponents::locate(const UniformLookup& at) {
    inputs.locate(at);
    live.locate(at);
    baked.locate(at);
    transfer.locate(at);
    march.locate(at);
    pages.locate(at);
    slice.locate(at);
}

VolumeProgram link_volume_program(const GlFunctions& gl, const std::string& vertex,
                                  const std::string& fragment) {
    VolumeProgram p{make_program(gl, vertex, fragment), {}};
    const GLuint id = p.program.id();
    p.components.locate(
        [&](const std::string& name) { return gl.GetUniformLocation(id, name.c_str()); });
    return p;
}

}  // namespace volpaint
