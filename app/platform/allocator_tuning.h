// glibc's allocator, tuned for a software GL driver.
//
// llvmpipe allocates its vertex outputs anew for every draw call and frees
// them after. glibc returns freed memory at the top of the heap to the
// kernel past 128 KiB (M_TRIM_THRESHOLD) and serves blocks over 128 KiB (a
// dynamic M_MMAP_THRESHOLD) with mmap, so every draw page-faulted its
// buffers back in: measured (bench/objects_bench.sh), 64 objects of 2,048
// triangles took 70 ms a frame against 16.5 ms for one merged mesh of the
// same triangles, a quarter of the time in the kernel's page-fault handler.
// Keeping up to 256 MiB of freed heap and mapping only blocks of 32 MiB and
// more brings the 64 objects to the merged mesh's time (docs/performance.md).
// Called first thing by each front end; the peak memory is unchanged, what
// was freed is kept for reuse instead of being returned.
#pragma once

namespace sp {

void tuneAllocatorForSoftwareGl();

}  // namespace sp
