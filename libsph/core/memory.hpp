#pragma once
#include <cstdint>

namespace sph {

/// Peak resident set size of this process in bytes (VmHWM), 0 where it cannot be read.
std::uint64_t peak_rss_bytes();

/// The memory the machine has available now (MemAvailable of /proc/meminfo) in bytes, 0 where
/// it cannot be read.
std::uint64_t available_memory_bytes();

}  // namespace sph
