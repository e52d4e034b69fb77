#include "particula/core/huge_page_allocator.hpp"

#include <cstdint>
#include <numeric>

#include <gtest/gtest.h>

namespace {

using particula::HugePageAllocator;
using particula::ParticleVector;

TEST(HugePageAllocator, LargeBlocksAreAlignedToHugePages) {
    HugePageAllocator<double> alloc;
    const std::size_t n = (std::size_t(3) << 20) / sizeof(double); // 3 MiB
    double *p = alloc.allocate(n);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % HugePageAllocator<double>::huge_page, 0u);
    for (std::size_t i = 0; i < n; ++i) p[i] = double(i); // the whole block is usable
    EXPECT_EQ(p[n - 1], double(n - 1));
    alloc.deallocate(p, n);
}

TEST(HugePageAllocator, SmallBlocksKeepTheTypesAlignment) {
    struct alignas(64) Line {
        double x[8];
    };
    HugePageAllocator<Line> alloc;
    Line *p = alloc.allocate(3);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(p) % 64, 0u);
    alloc.deallocate(p, 3);
}

TEST(HugePageAllocator, VectorsKeepTheirValuesAcrossTheThreshold) {
    // Growing from small blocks into huge-page ones and back must copy every value.
    ParticleVector<std::uint32_t> v;
    const std::size_t n = std::size_t(1) << 20; // 4 MiB of uint32
    for (std::size_t i = 0; i < n; ++i) v.push_back(std::uint32_t(i));
    std::uint64_t sum = std::accumulate(v.begin(), v.end(), std::uint64_t(0));
    EXPECT_EQ(sum, std::uint64_t(n) * (n - 1) / 2);
    v.resize(100);
    v.shrink_to_fit();
    EXPECT_EQ(v[99], 99u);
}

TEST(HugePageAllocator, RefusesSizesThatOverflow) {
    HugePageAllocator<double> alloc;
    volatile std::size_t too_many = std::size_t(-1) / 4; // not a constant the compiler folds
    EXPECT_THROW((void)alloc.allocate(too_many), std::bad_array_new_length);
}

} // namespace
