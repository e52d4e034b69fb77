#pragma once
// An allocator for the large per-particle arrays: blocks of 2 MiB and more are aligned to 2 MiB
// and marked for transparent huge pages (Linux madvise, where the kernel's setting is "madvise"
// as on Debian), so that a pair loop walking tens of megabytes of neighbour data misses the TLB
// rarely.  Smaller blocks come from std::allocator.  Elsewhere it is a plain allocator.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace particula {

template <class T>
struct HugePageAllocator {
    using value_type = T;
    static constexpr std::size_t huge_page = std::size_t(1) << 21;

    HugePageAllocator() noexcept = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U> &) noexcept {}

    /// No object beyond a quarter of the address space (so that rounding up cannot overflow).
    std::size_t max_size() const noexcept { return (std::size_t(PTRDIFF_MAX) / 2) / sizeof(T); }

    T *allocate(std::size_t n) {
        if (n > max_size()) throw std::bad_array_new_length();
        const std::size_t bytes = n * sizeof(T);
        if (bytes < huge_page) return std::allocator<T>().allocate(n);
        const std::size_t rounded = (bytes + huge_page - 1) / huge_page * huge_page;
        void *p = std::aligned_alloc(huge_page, rounded);
        if (p == nullptr) throw std::bad_alloc();
#if defined(__linux__) && defined(MADV_HUGEPAGE)
        // Advice only: where the kernel refuses, the block stays in small pages.
        (void)::madvise(p, rounded, MADV_HUGEPAGE);
#endif
        return static_cast<T *>(p);
    }
    void deallocate(T *p, std::size_t n) noexcept {
        if (n * sizeof(T) < huge_page)
            std::allocator<T>().deallocate(p, n);
        else
            std::free(p);
    }

    template <class U>
    bool operator==(const HugePageAllocator<U> &) const noexcept {
        return true;
    }
};

/// A vector of per-particle values in huge pages where they are large.
template <class T>
using ParticleVector = std::vector<T, HugePageAllocator<T>>;

} // namespace particula
