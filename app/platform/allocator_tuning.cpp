#include "platform/allocator_tuning.h"

#include <malloc.h>

namespace sp {

void tuneAllocatorForSoftwareGl() {
#if defined(__GLIBC__)
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
#endif
}

}  // namespace sp
