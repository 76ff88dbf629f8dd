// The process's resident memory (RSS) as the kernel counts it, for soak runs and statistics.
// Linux only (/proc/self); elsewhere the functions return nothing. Depends on nothing.
#pragma once

#include <cstdint>
#include <optional>

namespace specula {

// Bytes of the process's memory resident in RAM now: the second field of /proc/self/statm
// (pages) times the page size. Includes the GL driver's memory: with Mesa llvmpipe, textures,
// render targets and compiled shaders live in ordinary process memory, so this is where a
// software-GL leak shows. Pages the allocator keeps after free() still count, so RSS rises to
// a working set and stays there rather than falling back. nullopt when /proc is unavailable.
std::optional<std::int64_t> residentBytes();

// The peak of residentBytes() over the process's life: VmHWM of /proc/self/status.
std::optional<std::int64_t> peakResidentBytes();

// Bytes the C allocator has handed out and not had back, over every arena (glibc mallinfo2:
// uordblks + hblkhd). Unlike RSS it ignores fragmentation and pages kept after free(), so it
// tells a leak (it climbs) from an allocator that holds on to memory (RSS climbs, this does
// not). Memory the GL driver maps itself (not through malloc) is not in it. nullopt without
// glibc.
std::optional<std::int64_t> heapInUseBytes();

}  // namespace specula
