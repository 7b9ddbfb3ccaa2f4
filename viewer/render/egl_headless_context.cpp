#include "viewer/render/egl_headless_context.h"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <cstdio>
#include <cstdlib>

namespace nb::viewer::render {
namespace {

std::string eglErrorText(const char* what) {
    return std::string(what) + " failed (EGL error 0x" + [] {
        char buffer[16];
        std::snprintf(buffer, sizeof buffer, "%04x", static_cast<unsigned>(eglGetError()));
        return std::string(buffer);
    }() + ")";
}

}  // namespace

std::unique_ptr<EglHeadlessContext> EglHeadlessContext::create(std::string& error) {
    if (!epoxy_has_egl()) {
        error = "EGL is not available (libEGL not found)";
        return nullptr;
    }
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (clientExtensions == nullptr ||
        !epoxy_extension_in_string(clientExtensions, "EGL_MESA_platform_surfaceless")) {
        error = "EGL has no surfaceless platform (EGL_MESA_platform_surfaceless)";
        return nullptr;
    }
    // Mesa's software rasterizer (llvmpipe) with its rasterizer threads kept about 380
    // bytes per drawn triangle resident after a frame of a million-triangle mesh (the
    // binned triangles of the frame); rasterizing on the calling thread frees them, and on
    // the two-core machines this runs on the frame took as long (0.19 s vs 0.20 s).
    // Headless rendering makes single images, so it takes the memory; a user's own
    // LP_NUM_THREADS wins.
    setenv("LP_NUM_THREADS", "0", 0);
    EGLDisplay display =
        eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) {
        error = eglErrorText("eglGetPlatformDisplayEXT(surfaceless)");
        return nullptr;
    }
    EGLint major = 0;
    EGLint minor = 0;
    if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
        error = eglErrorText("eglInitialize");
        return nullptr;
    }
    if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
        error = eglErrorText("eglBindAPI(EGL_OPENGL_API)");
        eglTerminate(display);
        return nullptr;
    }
    const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0,
                                       EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configCount = 0;
    // Surfaceless Mesa needs no config for a context (EGL_KHR_no_config_context), but
    // asking for one keeps older drivers happy; fall back to none.
    if (eglChooseConfig(display, configAttributes, &config, 1, &configCount) != EGL_TRUE ||
        configCount < 1) {
        config = EGL_NO_CONFIG_KHR;
    }
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                        3,
                                        EGL_CONTEXT_MINOR_VERSION,
                                        3,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                        EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
    if (context == EGL_NO_CONTEXT) {
        error = eglErrorText("eglCreateContext(OpenGL 3.3 core)");
        eglTerminate(display);
        return nullptr;
    }
    std::unique_ptr<EglHeadlessContext> result(new EglHeadlessContext());
    result->_display = display;
    result->_context = context;
    if (!result->makeCurrent()) {
        error = eglErrorText("eglMakeCurrent(surfaceless)");
        return nullptr;
    }
    return result;
}

EglHeadlessContext::~EglHeadlessContext() {
    if (_display != nullptr) {
        eglMakeCurrent(_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (_context != nullptr) {
            eglDestroyContext(_display, _context);
        }
        // eglTerminate is not called: the display is shared per process, and another
        // surfaceless context may still use it.
    }
}

bool EglHeadlessContext::makeCurrent() {
    return eglMakeCurrent(_display, EGL_NO_SURFACE, EGL_NO_SURFACE, _context) == EGL_TRUE;
}

void EglHeadlessContext::doneCurrent() {
    eglMakeCurrent(_display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

}  // namespace nb::viewer::render
