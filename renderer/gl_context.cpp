#include "renderer/gl_context.h"

namespace volpaint {

std::string GlContext::describe() const {
    const auto text = [this](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(gl().GetString(name));
        return std::string(s ? s : "?");
    };
    const std::string where = platform();
    return text(GL_VERSION) + " | " + text(GL_RENDERER) + (where.empty() ? "" : " | " + where);
}

}  // namespace volpaint
