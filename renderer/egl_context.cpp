#include "renderer/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "renderer/gl_check.h"
#include "renderer/gl_version.h"

namespace volpaint {

struct EglContext::Handle {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    EGLSurface surface = EGL_NO_SURFACE;
    std::string platform;  // which display answered, for logs
    std::string gl_version;

    Handle() = default;
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    // The display itself is not terminated: displays are process-wide (eglGetPlatformDisplay
    // hands every caller the same one), so terminating it would pull it from under other
    // contexts on it; initialising it again is a no-op.
    ~Handle() {
        if (display == EGL_NO_DISPLAY) return;
        if (context != EGL_NO_CONTEXT && eglGetCurrentContext() == context)
            eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
        if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
    }
};

namespace {

std::string error_text() {
    switch (const EGLint e = eglGetError()) {
        case EGL_SUCCESS:
            return "no EGL error";
        case EGL_NOT_INITIALIZED:
            return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS:
            return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC:
            return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE:
            return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG:
            return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT:
            return "EGL_BAD_CONTEXT";
        case EGL_BAD_DISPLAY:
            return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH:
            return "EGL_BAD_MATCH";
        case EGL_BAD_PARAMETER:
            return "EGL_BAD_PARAMETER";
        case EGL_BAD_SURFACE:
            return "EGL_BAD_SURFACE";
        default:
            return unnamed_error("EGL", e);
    }
}

bool has_extension(const char* list, std::string_view name) {
    std::istringstream words(list ? list : "");
    for (std::string w; words >> w;)
        if (w == name) return true;
    return false;
}

template <class Function>
Function proc(const char* name) {
    return reinterpret_cast<Function>(eglGetProcAddress(name));
}

struct Device {
    EGLDeviceEXT device;
    std::string label;  // "Mesa software" or the DRM node, e.g. /dev/dri/card0
};

// A device's kind for the log; Mesa's software device is llvmpipe.
Device describe_device(EGLDeviceEXT d) {
    const auto query_string = proc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
    const char* ext = query_string ? query_string(d, EGL_EXTENSIONS) : nullptr;
    if (has_extension(ext, "EGL_MESA_device_software")) return {d, "Mesa software"};
    const char* node = has_extension(ext, "EGL_EXT_device_drm")
                           ? query_string(d, EGL_DRM_DEVICE_FILE_EXT)
                           : nullptr;
    return {d, node ? node : "hardware"};
}

// EGL_PLATFORM_DEVICE_EXT devices, hardware before Mesa's software device, so a GPU node's card
// wins over llvmpipe. Empty (with `why`) when the extension or any device is missing.
std::vector<Device> devices_hardware_first(std::string& why) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const auto query_devices = proc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    if (!has_extension(client, "EGL_EXT_device_enumeration") || !query_devices) {
        why = "EGL_EXT_device_enumeration not offered";
        return {};
    }
    EGLint count = 0;
    std::vector<EGLDeviceEXT> all(16);
    if (!query_devices(EGLint(all.size()), all.data(), &count) || count == 0) {
        why = "no EGL devices";
        return {};
    }
    std::vector<Device> hardware, software;
    for (EGLint i = 0; i < count; ++i) {
        Device d = describe_device(all[std::size_t(i)]);
        (d.label == "Mesa software" ? software : hardware).push_back(std::move(d));
    }
    hardware.insert(hardware.end(), software.begin(), software.end());
    return hardware;
}

EGLConfig choose_config(EGLDisplay display) {
    const EGLint attribs[] = {EGL_SURFACE_TYPE,
                              EGL_PBUFFER_BIT,
                              EGL_RENDERABLE_TYPE,
                              EGL_OPENGL_BIT,
                              EGL_RED_SIZE,
                              8,
                              EGL_GREEN_SIZE,
                              8,
                              EGL_BLUE_SIZE,
                              8,
                              EGL_ALPHA_SIZE,
                              8,
                              EGL_NONE};
    EGLConfig config = nullptr;
    EGLint found = 0;
    if (!eglChooseConfig(display, attribs, &config, 1, &found) || found == 0) return nullptr;
    return config;
}

// 4.5 core where the driver has it (what llvmpipe and NVIDIA give), else the renderer's floor.
EGLContext create_core_context(EGLDisplay display, EGLConfig config, std::string& version) {
    const GlVersion wanted[] = {{4, 5}, kGlVersion};
    for (const GlVersion& v : wanted) {
        const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                  v.major,
                                  EGL_CONTEXT_MINOR_VERSION,
                                  v.minor,
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                  EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                  EGL_NONE};
        EGLContext c = eglCreateContext(display, config, EGL_NO_CONTEXT, attribs);
        if (c != EGL_NO_CONTEXT) {
            version = std::to_string(v.major) + "." + std::to_string(v.minor);
            return c;
        }
    }
    return EGL_NO_CONTEXT;
}

// The image lives in a pbuffer, not a window: the renderer draws into framebuffer 0, which a
// surfaceless context would leave undefined.
bool open_on(EGLDisplay display, int width, int height, EglContext::Handle& h, std::string& why) {
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) {
        why = "cannot initialise the display (" + error_text() + ")";
        return false;
    }
    h.display = display;
    if (!eglBindAPI(EGL_OPENGL_API)) {
        why = "no desktop OpenGL API (" + error_text() + ")";
        return false;
    }
    EGLConfig config = choose_config(display);
    if (!config) {
        why = "no RGBA8 OpenGL pbuffer config";
        return false;
    }
    h.context = create_core_context(display, config, h.gl_version);
    if (h.context == EGL_NO_CONTEXT) {
        why = std::string("cannot create an OpenGL ") + gl_version_text() +
              " core-profile context (" + error_text() + ")";
        return false;
    }
    const EGLint size[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
    h.surface = eglCreatePbufferSurface(display, config, size);
    if (h.surface == EGL_NO_SURFACE) {
        why = "cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
              " pbuffer (" + error_text() + ")";
        return false;
    }
    if (!eglMakeCurrent(display, h.surface, h.surface, h.context)) {
        why = "cannot make the context current (" + error_text() + ")";
        return false;
    }
    return true;
}

std::unique_ptr<EglContext::Handle> try_devices(int width, int height, std::string& why) {
    why.clear();
    const auto devices = devices_hardware_first(why);
    const auto get_display = proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    for (std::size_t i = 0; i < devices.size() && get_display; ++i) {
        auto h = std::make_unique<EglContext::Handle>();
        std::string failed;
        const std::string name = "device " + std::to_string(i) + " (" + devices[i].label + ")";
        if (open_on(get_display(EGL_PLATFORM_DEVICE_EXT, devices[i].device, nullptr), width, height,
                    *h, failed)) {
            h->platform = "EGL " + name;
            return h;
        }
        why += (why.empty() ? "" : "; ") + name + ": " + failed;
    }
    return nullptr;
}

std::unique_ptr<EglContext::Handle> try_surfaceless(int width, int height, std::string& why) {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    const auto get_display = proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    if (!has_extension(client, "EGL_MESA_platform_surfaceless") || !get_display) {
        why = "EGL_MESA_platform_surfaceless not offered";
        return nullptr;
    }
    auto h = std::make_unique<EglContext::Handle>();
    if (!open_on(get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), width,
                 height, *h, why))
        return nullptr;
    h->platform = "EGL surfaceless";
    return h;
}

std::unique_ptr<EglContext::Handle> open_any(int width, int height, EglPlatform which) {
    std::string device_why = "not tried", surfaceless_why = "not tried";
    if (which != EglPlatform::Surfaceless)
        if (auto h = try_devices(width, height, device_why)) return h;
    if (which != EglPlatform::Device)
        if (auto h = try_surfaceless(width, height, surfaceless_why)) return h;
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    throw std::runtime_error(
        "EGL: no display could be made: device platform: " + device_why +
        "; surfaceless platform: " + surfaceless_why + " (client extensions: " +
        (client && *client ? client : "none; is an EGL vendor library installed?") + ")");
}

}  // namespace

EglContext::EglContext(int width, int height, EglPlatform platform) {
    if (width <= 0 || height <= 0)
        throw std::invalid_argument("EGL: image size must be positive, got " +
                                    std::to_string(width) + "x" + std::to_string(height));
    width_ = width;
    height_ = height;
    handle_ = open_any(width, height, platform);
    gl_ = load_gl_functions(
        [](const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); });
}

EglContext::~EglContext() = default;

void EglContext::make_current() {
    if (!eglMakeCurrent(handle_->display, handle_->surface, handle_->surface, handle_->context))
        throw std::runtime_error("EGL: cannot make the context current (" + error_text() + ")");
}

void EglContext::present() {
    gl_.Finish();
}

std::string EglContext::platform() const {
    return handle_->platform + ", asked for " + handle_->gl_version + " core";
}

}  // namespace volpaint
