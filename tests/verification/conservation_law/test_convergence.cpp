// Observed orders and conservation of the particle method on the built-in cases, against the
// exact solutions of exact/ (Riemann and Lax-Oleinik).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "particula/io/config.hpp"
#include "particula/methods/conservation_law/factory.hpp"
#include "particula/methods/finite_volume/factory.hpp"

using particula::Real;

namespace {

std::string case_file(const std::string &name) {
    return std::string(PARTICULA_SOURCE_DIR) + "/cases/" + name + ".toml";
}

std::unique_ptr<particula::Simulation> make(const std::string &name,
                                            std::vector<std::string> overrides) {
    auto cfg = particula::io::Config::from_file(case_file(name), overrides);
    const std::string method = cfg.string("method");
    if (method == "finite_volume") return particula::finite_volume::make_finite_volume(cfg);
    return particula::conservation_law::make_conservation_law(cfg);
}

Real l1_at(const std::string &name, int count, const std::string &shocks, Real t) {
    auto sim = make(name, {"particles.count=" + std::to_string(count),
                           "conservation_law.shocks=\"" + shocks + "\""});
    while (sim->time() < t) sim->step(t);
    const auto e = sim->errors();
    EXPECT_EQ(e.size(), 1u);
    return e.empty() ? NAN : e[0].l1;
}

// Least-squares slope of log2(error) against log2(count), over all levels.
Real fitted_order(const std::vector<int> &counts, const std::vector<Real> &errors) {
    Real sx = 0, sy = 0, sxx = 0, sxy = 0;
    const Real n = Real(counts.size());
    for (std::size_t k = 0; k < counts.size(); ++k) {
        const Real x = std::log2(Real(counts[k])), y = std::log2(errors[k]);
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
    }
    return -(n * sxy - sx * sy) / (n * sxx - sx * sx);
}

} // namespace

// Farjoun & Seibold (2009), Fig. 6: O(h^2) at t = 10 with shock location.
TEST(ConservationLawVerification, QuarticSecondOrderAfterShocksEveryTreatment) {
    for (const std::string shocks : {"merge", "envelope", "shock_particles"}) {
        const std::vector<int> counts{400, 800, 1600};
        std::vector<Real> errors;
        for (int n : counts) {
            const Real e = l1_at("quartic", n, shocks, 10.0);
            ASSERT_TRUE(std::isfinite(e));
            errors.push_back(e);
        }
        EXPECT_GE(fitted_order(counts, errors), 1.8) << shocks;
    }
}

TEST(ConservationLawVerification, BurgersSineSecondOrderAfterBreaking) {
    for (const std::string shocks : {"merge", "envelope", "shock_particles"}) {
        const std::vector<int> counts{200, 400, 800};
        std::vector<Real> errors;
        for (int n : counts) {
            const Real e = l1_at("burgers_sine", n, shocks, 2.0);
            ASSERT_TRUE(std::isfinite(e));
            errors.push_back(e);
        }
        EXPECT_GE(fitted_order(counts, errors), 1.8) << shocks;
    }
}

// Every case without a source: the conserved area (periodic: the mass; bounded: the mass
// corrected by what crossed the boundaries) stays within 1e-13 relative at every step.
TEST(ConservationLawVerification, AreaConservedInEveryCase) {
    for (const std::string name :
         {"burgers_shock", "burgers_rarefaction", "burgers_transonic", "burgers_sine",
          "traffic_redlight", "quartic", "buckley_leverett", "burgers_tent", "burgers_ramp"}) {
        for (const std::string shocks : {"merge", "track", "shock_particles"}) {
            auto sim = make(name, {"conservation_law.shocks=\"" + shocks + "\""});
            auto conserved = [&] { return sim->totals()[sim->totals().size() > 2 ? 1 : 0].second; };
            const Real a0 = conserved();
            auto cfg = particula::io::Config::from_file(case_file(name));
            const Real t_end = cfg.real("time.end");
            while (sim->time() < t_end) {
                sim->step(t_end);
                const Real a = conserved();
                ASSERT_TRUE(std::isfinite(a));
                ASSERT_NEAR(a, a0, 1e-13 * std::abs(a0)) << name << " " << shocks;
            }
        }
    }
}

// The finite-volume reference: about first order once a shock is present.
TEST(ConservationLawVerification, FiniteVolumeFirstOrderWithShock) {
    const std::vector<int> counts{200, 400, 800};
    std::vector<Real> errors;
    for (int n : counts) {
        auto sim = make("burgers_shock",
                        {"method=\"finite_volume\"", "particles.count=" + std::to_string(n)});
        while (sim->time() < 0.5) sim->step(0.5);
        errors.push_back(sim->errors().at(0).l1);
        ASSERT_TRUE(std::isfinite(errors.back()));
    }
    const Real order = fitted_order(counts, errors);
    EXPECT_GT(order, 0.8);
    EXPECT_LT(order, 1.3);
}
