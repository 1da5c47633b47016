#pragma once
// What this machine can still give a run: read before anything large is
// allocated, so a scene that cannot fit is refused instead of swapping.

namespace salto {

// Bytes the kernel reports as available (MemAvailable in /proc/meminfo:
// free memory plus what caches would give back); 0 when unknown.
double available_memory_bytes();

} // namespace salto
