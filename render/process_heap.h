// Process-wide heap tuning for short renderer processes on machines where fresh memory pages are dear.
#pragma once

#include <cstddef>

namespace render {

/// Makes the next `bytes` of large allocations of the calling thread's process cheap to touch: large blocks
/// are taken from the main heap and kept there after they are freed (glibc mallopt), and `bytes` of it are
/// faulted in at once, as transparent huge pages where the kernel offers them. Worth it for a process that
/// renders a few frames and exits (a first frame writes some 15 MB: multisampled targets, shadow map, images,
/// compression state), where each 4 KiB page fault costs microseconds (docs/benchmarks.md, "Rendering", has the
/// whole process with and without it); harmless elsewhere.
/// Process-wide: call it from a program's main thread, before the Renderer, and never from a library.
void reserveRenderHeap(std::size_t bytes = 24u << 20);

}  // namespace render
