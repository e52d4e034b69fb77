#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "particula/mls/neighbours.hpp"

using namespace particula;
using namespace particula::mls;

namespace {
std::vector<Real> sorted_points(std::size_t n, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<Real> u(0, 1);
    std::vector<Real> x(n);
    for (auto &v : x) v = u(rng);
    std::sort(x.begin(), x.end());
    return x;
}
} // namespace

TEST(MlsNeighbours, NearestWindowMatchesBruteForce) {
    const auto x = sorted_points(200, 3);
    std::vector<Vec<1>> p(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) p[i][0] = x[i];
    for (std::size_t k : {1u, 3u, 7u, 12u}) {
        for (std::size_t c = 0; c < x.size(); c += 7) {
            const Window w = nearest_window(x, c, k);
            ASSERT_EQ(w.size(), k);
            ASSERT_LE(w.first, c);
            ASSERT_GT(w.last, c);
            auto brute = k_nearest<1>(p, p[c], k);
            std::sort(brute.begin(), brute.end());
            // Same farthest distance (the sets agree up to ties).
            Real dw = 0, db = 0;
            for (std::size_t i = w.first; i < w.last; ++i) dw = std::max(dw, std::abs(x[i] - x[c]));
            for (auto i : brute) db = std::max(db, std::abs(x[i] - x[c]));
            EXPECT_DOUBLE_EQ(dw, db);
        }
    }
}

TEST(MlsNeighbours, RadiusWindowMatchesBruteForceAndWidens) {
    const auto x = sorted_points(300, 5);
    std::vector<Vec<1>> p(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) p[i][0] = x[i];
    for (std::size_t c = 0; c < x.size(); c += 11) {
        const Window w = radius_window(x, c, 0.02, 1);
        const auto brute = within_radius<1>(p, p[c], 0.02);
        ASSERT_EQ(w.size(), brute.size());
        EXPECT_EQ(w.first, brute.front());
        const Window wide = radius_window(x, c, 1e-9, 5);
        EXPECT_EQ(wide.size(), 5u);
    }
}

TEST(MlsNeighbours, KNearestIn3D) {
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<Real> u(-1, 1);
    std::vector<Vec<3>> p(500);
    for (auto &v : p)
        for (int d = 0; d < 3; ++d) v[d] = u(rng);
    const Vec<3> c{{0.1, -0.2, 0.3}};
    const auto nn = k_nearest<3>(p, c, 20);
    ASSERT_EQ(nn.size(), 20u);
    for (std::size_t i = 1; i < nn.size(); ++i)
        EXPECT_LE(norm2(p[nn[i - 1]] - c), norm2(p[nn[i]] - c));
    const Real r = norm(p[nn.back()] - c) * (1 + 1e-12); // sqrt rounding
    EXPECT_EQ(within_radius<3>(p, c, r).size(), 20u);
}
