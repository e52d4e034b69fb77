#include "particula/io/memory.hpp"

#include <fstream>
#include <string>

#include <fmt/format.h>
#include <unistd.h>

#include "particula/core/error.hpp"
#include "particula/io/config.hpp"

namespace particula::io {

std::uint64_t available_memory() {
    std::ifstream in("/proc/meminfo");
    std::string name;
    std::uint64_t kib = 0;
    std::string unit;
    while (in >> name >> kib >> unit)
        if (name == "MemAvailable:") return kib * 1024;
    const long pages = ::sysconf(_SC_AVPHYS_PAGES), size = ::sysconf(_SC_PAGESIZE);
    return pages > 0 && size > 0 ? std::uint64_t(pages) * std::uint64_t(size) : UINT64_MAX;
}

void check_memory(std::string_view what, double count, double bytes_each, std::string_view remedy) {
    const double need = count * bytes_each;
    const double have = double(available_memory());
    if (need <= have) return; // also false for NaN: refused below
    throw InputError(fmt::format("{} would hold {:.3g} particles, about {:.3g} GB at {:.0f} bytes "
                                 "each, more than the {:.3g} GB of memory available: {}",
                                 what, count, need / 1e9, bytes_each, have / 1e9, remedy));
}

void check_count_memory(Config &cfg, std::string_view key, double bytes_each) {
    if (!cfg.has(key)) return;
    const double count = double(cfg.integer(key)); // the method checks its own bounds
    try {
        check_memory("the run", count, bytes_each, fmt::format("make {} smaller", key));
    } catch (const InputError &e) {
        cfg.fail(key, e.what());
    }
}

} // namespace particula::io
