#pragma once
// The memory a run may use: checked before a method allocates its particles, so that a case
// too large for the machine is refused with a message (exit 2) instead of being killed.
#include <cstdint>
#include <string_view>

namespace particula::io {

/// Bytes of memory available to a new allocation: MemAvailable of /proc/meminfo, else the free
/// physical pages (sysconf).
std::uint64_t available_memory();

/// InputError when `count` items of about `bytes_each` bytes exceed the available memory (or
/// are not a finite count): "<what> would hold N particles, about X GB ..., more than the Y GB
/// available: <remedy>".
void check_memory(std::string_view what, double count, double bytes_each, std::string_view remedy);

class Config;
/// check_memory for the count the case gives as `key` (if it gives one), refused under that key.
void check_count_memory(Config &cfg, std::string_view key, double bytes_each);

} // namespace particula::io
