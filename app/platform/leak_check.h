// Sanitizer builds only: LeakSanitizer's check, run while the GL driver is
// still loaded. Mesa unloads its driver at eglTerminate / glfwTerminate, and a
// leak inside it reported at exit points at an address no module holds any
// more, so the suppressions that name Mesa's and LLVM's libraries
// (tests/sanitizers/lsan.supp) could not match it. The platform layer calls
// this just before it tears the context down; LSan checks once per process,
// so the check at exit is then skipped. (Keeping the driver mapped with
// RTLD_NODELETE instead was tried: LSan's tracer then crashed on some runs
// while walking the threads' dynamic TLS.) In normal builds it does nothing.
#pragma once

namespace sp {

void checkLeaksBeforeDriverUnloads();

}  // namespace sp
