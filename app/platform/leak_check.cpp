#include "platform/leak_check.h"

#ifdef SP_SANITIZER_BUILD
#include <sanitizer/lsan_interface.h>
#endif

namespace sp {

void checkLeaksBeforeDriverUnloads() {
#ifdef SP_SANITIZER_BUILD
    __lsan_do_leak_check();
#endif
}

}  // namespace sp
