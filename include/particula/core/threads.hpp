#pragma once
// How many OpenMP threads a loop gets: a fork-join loop pays a wake-up and a barrier per region,
// and on a machine busy with other work a thread that the kernel has descheduled holds every
// barrier until it runs again. A loop therefore takes a thread only for enough work to hide
// that: at most one thread per `min_per_thread` units of work, one thread below it.
#include <algorithm>
#include <cstddef>

#include <omp.h>

namespace particula {

/// Threads for a loop of `work` units (particles, pairs) of which each thread should get at
/// least `min_per_thread`: between 1 and the OpenMP maximum (the `--threads` setting).
inline int loop_threads(std::size_t work, std::size_t min_per_thread) {
    const auto most = std::size_t(std::max(1, omp_get_max_threads()));
    const std::size_t useful = work / std::max<std::size_t>(1, min_per_thread);
    return int(std::clamp<std::size_t>(useful, 1, most));
}

} // namespace particula
