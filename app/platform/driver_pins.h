// Sanitizer builds only: keeps the GL driver's shared objects (Mesa's DRI
// driver, LLVM, the EGL/GLX vendor libraries) mapped until the process ends.
// Mesa unloads its driver at eglTerminate / XCloseDisplay, and a leak inside
// it is then reported at exit against an address no module holds any more,
// so LeakSanitizer's suppressions, which name those libraries
// (tests/sanitizers/lsan.supp), could not match it. In normal builds this
// does nothing.
#pragma once

namespace sp {

void pinGlDriverModules();

}  // namespace sp
