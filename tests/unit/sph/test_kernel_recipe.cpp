// The recipe "add a kernel" of docs/architecture.md, followed once: a new kernel type (Lucy's
// quartic, Lucy 1977: f = (1 + 3q)(1 - q)^3 on q < 1, sigma = 5/4, 5/pi, 105/(16 pi)) and one
// entry in a kernel list give its name, its run-time choice and the typed dispatch, and the SPH
// engine runs with it: densities are the kernel sums they should be.
#include <array>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/solver.hpp"
#include "particula/kernels/kernels.hpp"
#include "particula/methods/sph/initial.hpp"
#include "particula/neighbours/cell_list.hpp"

using namespace particula;
using namespace particula::sph;

namespace {

template <int D>
struct Lucy : kernels::detail::KernelBase<D, Lucy<D>> {
    static constexpr const char *name = "lucy";
    static constexpr Real support = 1;
    static constexpr Real default_eta = 2.4;
    static constexpr Real sigma() {
        if constexpr (D == 1)
            return Real(5) / 4;
        else if constexpr (D == 2)
            return 5 / std::numbers::pi;
        else
            return 105 / (16 * std::numbers::pi);
    }
    static constexpr Real f(Real q) {
        const Real t = kernels::detail::pos(1 - q);
        return (1 + 3 * q) * t * t * t;
    }
    static constexpr Real df(Real q) {
        const Real t = kernels::detail::pos(1 - q);
        return -12 * q * t * t;
    }
};

using WithLucy = kernels::KernelList<kernels::CubicSpline, Lucy>;

} // namespace

TEST(KernelRecipe, OneEntryGivesNameChoiceAndDispatch) {
    static_assert(WithLucy::names_unique());
    EXPECT_EQ(WithLucy::size, 2u);
    EXPECT_EQ(WithLucy::names[1], "lucy");
    EXPECT_EQ(WithLucy::index_of<Lucy>(), 1u);
    const Real support = WithLucy::visit<3>(1, [](auto k) { return decltype(k)::support; });
    EXPECT_EQ(support, 1);
}

TEST(KernelRecipe, NormalisedInEveryDimension) {
    // Midpoint rule on the radial integral, 20000 cells: error O(1e-9) for this quartic.
    auto total = [](auto k, Real shell_factor, int power) {
        using K = decltype(k);
        const int cells = 20000;
        Real s = 0;
        for (int c = 0; c < cells; ++c) {
            const Real q = (Real(c) + Real(0.5)) / cells;
            s += shell_factor * std::pow(q, power) * K::sigma() * K::f(q) / cells;
        }
        return s;
    };
    EXPECT_NEAR(total(Lucy<1>{}, 2, 0), 1, 1e-8);
    EXPECT_NEAR(total(Lucy<2>{}, 2 * std::numbers::pi, 1), 1, 1e-8);
    EXPECT_NEAR(total(Lucy<3>{}, 4 * std::numbers::pi, 2), 1, 1e-8);
}

TEST(KernelRecipe, TheEngineSumsTheNewKernel) {
    Settings s;
    s.eta = Lucy<2>::default_eta;
    s.h_tolerance = 1e-8;
    const Box<2> box(Vec<2>::filled(0), Vec<2>::filled(1), {true, true});
    auto ic = uniform_box<2>(box, {Boundary::periodic, Boundary::periodic}, 12, Lattice::cubic, 1.0,
                             1.0, s);
    Solver<2, Lucy<2>, neighbours::CellList<2>> sim(std::move(ic), s);
    const auto x = sim.x();
    const auto m = sim.m();
    for (std::size_t i = 0; i < sim.size(); i += 17) {
        const Real h = sim.h()[i];
        Real rho = 0;
        for (std::size_t j = 0; j < sim.size(); ++j)
            rho += m[j] * Lucy<2>::w(norm(box.separation(x[i], x[j])), h);
        // The engine's density is the brute-force kernel sum at its h (round-off of a sum of
        // about 20 terms), and h solves rho h^2 = m eta^2 to the h tolerance.
        EXPECT_NEAR(sim.rho()[i], rho, 1e-12 * rho) << i;
        EXPECT_NEAR(sim.rho()[i] * h * h / (m[i] * s.eta * s.eta), 1, 1e-6) << i;
    }
}
