#include "renderer/osmesa_context.h"

#include <GL/osmesa.h>

#include <stdexcept>
#include <string>

#include "renderer/gl_version.h"

namespace volpaint {

struct OsMesaContext::Handle {
    OSMesaContext context = nullptr;
    ~Handle() {
        if (context) OSMesaDestroyContext(context);
    }
};

OsMesaContext::OsMesaContext(int width, int height) : handle_(std::make_unique<Handle>()) {
    const int attribs[] = {OSMESA_FORMAT,
                           OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,
                           0,
                           OSMESA_PROFILE,
                           OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION,
                           kGlVersion.major,
                           OSMESA_CONTEXT_MINOR_VERSION,
                           kGlVersion.minor,
                           0};
    handle_->context = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!handle_->context)
        throw std::runtime_error(std::string("OSMesa: cannot create an OpenGL ") +
                                 gl_version_text() + " core-profile context");
    resize(width, height);
    gl_ = load_gl_functions(
        [](const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); });
}

OsMesaContext::~OsMesaContext() = default;

void OsMesaContext::resize(int width, int height) {
    if (width <= 0 || height <= 0)
        throw std::invalid_argument("OSMesa: image size must be positive, got " +
                                    std::to_string(width) + "x" + std::to_string(height));
    width_ = width;
    height_ = height;
    colour_.assign(std::size_t(width) * height * 4, 0);
    if (!OSMesaMakeCurrent(handle_->context, colour_.data(), GL_UNSIGNED_BYTE, width, height))
        throw std::runtime_error("OSMesa: cannot make the context current");
}

void OsMesaContext::present() {
    gl_.Finish();
}

void OsMesaContext::make_current() {
    if (!OSMesaMakeCurrent(handle_->context, colour_.data(), GL_UNSIGNED_BYTE, width_, height_))
        throw std::runtime_error("OSMesa: cannot make the context current");
}

}  // namespace volpaint
