// Kelvin-Helmholtz 2D (cases/kelvin_helmholtz_2d.toml as shipped): the seeded mode must grow at
// a rate linear theory allows for a shear layer the kernel resolves, and the density step must
// stay within the kernel's reach of the interfaces while it grows.
#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "particula/io/config.hpp"
#include "particula/methods/sph/factory.hpp"

using namespace particula;

namespace {

const std::vector<Real> &field(const Snapshot &s, const std::string &h5) {
    for (const auto &f : s.fields)
        if (f.hdf5_name == h5) return f.values;
    throw std::runtime_error("no field " + h5);
}

struct Measure {
    Real amplitude = 0; ///< McNally et al. (2012) eqs. 10-13, the v_y mode at k = 4 pi
    Real width = 0;     ///< area with rho in the 10-90% band of the jump per interface length
};

// The unit box of the case: interfaces at y = 1/4 and 3/4, rho 1 | 2.
Measure measure(const Snapshot &s) {
    const auto &rho = field(s, "Densities");
    const auto &m = field(s, "Masses");
    const Real k = 4 * std::numbers::pi;
    Real ss = 0, cc = 0, dd = 0, band = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const Real x = s.coordinates[i][0], y = s.coordinates[i][1];
        const Real V = m[i] / rho[i];
        const Real w =
            y < 0.5 ? std::exp(-k * std::abs(y - 0.25)) : std::exp(-k * std::abs((1 - y) - 0.25));
        const Real vy = s.velocities[i][1];
        ss += vy * V * std::sin(k * x) * w;
        cc += vy * V * std::cos(k * x) * w;
        dd += V * w;
        if (rho[i] > 1.1 && rho[i] < 1.9) band += V;
    }
    return {2 * std::sqrt((ss / dd) * (ss / dd) + (cc / dd) * (cc / dd)), band / 2};
}

} // namespace

TEST(SphSlow, KelvinHelmholtzGrowthAndSharpContact) {
    auto cfg = io::Config::from_file(std::string(PARTICULA_SOURCE_DIR) +
                                     "/cases/kelvin_helmholtz_2d.toml");
    auto sim = sph::make_sph(cfg);
    const Real t0 = 0.1, t1 = 0.5; // after the seed's transient (it is not the eigenmode)
    while (sim->time() < t0) sim->step(t0);
    const Measure a = measure(sim->snapshot());
    while (sim->time() < t1) sim->step(t1);
    const Measure b = measure(sim->snapshot());
    ASSERT_TRUE(std::isfinite(a.amplitude) && std::isfinite(b.amplitude));
    ASSERT_GT(a.amplitude, 0);
    // Linear theory of a vortex sheet: omega = k dv sqrt(rho1 rho2)/(rho1 + rho2) = 5.92.
    // SPH resolves the shear layer over about a kernel radius H = 2h (h = 1.5/64 outside):
    // Rayleigh's piecewise-linear layer of thickness delta = H (k delta = 0.59) grows at 0.63
    // of the sheet's rate, so at least half of it must be reached.
    const Real omega = 4 * std::numbers::pi * 1.0 * std::sqrt(2.0) / 3.0;
    const Real efolds = std::log(b.amplitude / a.amplitude);
    fmt::print("KH: amplitude {:.4e} at t = {} -> {:.4e} at t = {}: {:.2f} e-folds (theory "
               "{:.2f}); density band width {:.4f}\n",
               a.amplitude, t0, b.amplitude, t1, efolds, omega * (t1 - t0), b.width);
    EXPECT_GE(efolds, 0.5 * omega * (t1 - t0));
    // The contact stays resolved by the kernel: its 10-90% band no wider than one kernel
    // diameter 2H = 4h of the outer particles (the summation alone smooths it over +-H).
    const Real h_out = 1.5 / 64;
    EXPECT_LT(b.width, 4 * h_out);
}
