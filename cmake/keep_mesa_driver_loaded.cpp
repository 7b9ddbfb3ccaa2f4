// Linked only into the sanitizer build's programs that draw through GLX (the viewer's
// window, the GUI tests; see viewer/ui/CMakeLists.txt). Mesa unloads its DRI driver
// (swrast_dri.so) when the X display closes, and with the driver go its globals, the only
// pointers to a few blocks it keeps for the whole process. LeakSanitizer looks at exit,
// after that, and reports those blocks as leaks allocated from an unknown module: no
// suppression can name a module that is gone. Opening the driver once more, never to be
// unloaded (RTLD_NODELETE), keeps its globals mapped, so the blocks stay reachable and
// a real leak of ours is still reported. See tests/lsan.supp.
#include <dlfcn.h>

namespace {

__attribute__((constructor)) void keepMesaDriverLoaded() {
    // Without the driver there is nothing to keep; dlopen's failure is harmless.
    (void)::dlopen(NB_MESA_DRI_DRIVER, RTLD_LAZY | RTLD_LOCAL | RTLD_NODELETE);
}

}  // namespace
