#pragma once

#include <memory>
#include <string>

namespace nb::viewer::render {

/// An OpenGL 3.3+ core context with no window and no display server: EGL on Mesa's
/// surfaceless platform (EGL_PLATFORM_SURFACELESS_MESA). There is no default
/// framebuffer, so everything is drawn into framebuffer objects (see renderImage). Used
/// by the headless viewer, golden-image tests and benchmarks.
///
/// One context per object; the thread that calls makeCurrent() owns it until
/// doneCurrent(). Destroying the object destroys the context.
class EglHeadlessContext {
public:
    /// Creates and makes current a surfaceless core context. Returns nullptr with the
    /// reason in `error` when EGL, the platform or GL 3.3 core is missing.
    static std::unique_ptr<EglHeadlessContext> create(std::string& error);

    ~EglHeadlessContext();
    EglHeadlessContext(const EglHeadlessContext&) = delete;
    EglHeadlessContext& operator=(const EglHeadlessContext&) = delete;

    bool makeCurrent();
    void doneCurrent();

private:
    EglHeadlessContext() = default;

    void* _display = nullptr;
    void* _context = nullptr;
};

}  // namespace nb::viewer::render
