#pragma once
// The MLS scheme's dam breaks measured the same way at every resolution: shared by the
// verification test (N = 400) and the slow study (N = 800).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "case_run.hpp"
#include "dam_break_metrics.hpp"
#include "particula/methods/shallow_water/simulation.hpp"

namespace particula::shallow_water::checks {

inline Real depth_l1(const Simulation &sim) {
    for (const auto &f : sim.errors())
        if (f.field == "depth") return f.l1;
    return NAN;
}

/// The overrides that take the overshoot out of the MLS scheme's bores: the Riemann
/// dissipation's velocity reconstruction bounded by the outer neighbour (TVD) and the linear
/// pair viscosity raised to 2.5.
inline std::vector<std::string> without_overshoot() {
    return {"viscosity.riemann_tvd=true", "viscosity.linear=2.5"};
}

/// dam_break_wet with depths hl | hr at n particles by the MLS scheme (with `extra` overrides):
/// runs to the end, mass exact, the bore within two local spacings of its exact position and,
/// where max_overshoot is given, the depth above the exact middle state by less than that
/// fraction of the jump.
inline void check_mls_wet_dam_break(Real hl, Real hr, std::size_t n,
                                    std::vector<std::string> extra = {}, Real max_overshoot = NAN) {
    const exact::ShallowWaterRiemann rp({hl, 0}, {hr, 0}, 9.81, 1000);
    extra.push_back(count(n));
    extra.push_back("initial.left.depth=" + std::to_string(hl));
    extra.push_back("initial.right.depth=" + std::to_string(hr));
    auto r = make_case<ShallowWaterSimulation>("dam_break_wet", extra, "mls");
    const Real m0 = r.typed().solver().totals().mass;
    ASSERT_NO_THROW(advance(r, r.t_end)) << hl << "|" << hr << " N = " << n;
    const Solver &s = r.typed().solver();
    const auto b = measure_bore(rp, hr, r.t_end, s.x(), s.h());
    EXPECT_NEAR(s.totals().mass, m0, 1e-13 * m0);
    EXPECT_LT(b.offset(), 2.0) << hl << "|" << hr << " N = " << n;
    if (!std::isnan(max_overshoot)) EXPECT_LT(b.overshoot, max_overshoot) << hl << "|" << hr;
    std::printf("mls%s %g|%g N=%zu: depth L1 %.4e, bore %.2f (exact %.2f, %.2f spacings), "
                "overshoot %.2e of the jump at x = %.1f, %zu steps\n",
                extra.size() > 3 ? " (without overshoot)" : "", hl, hr, n, depth_l1(*r.sim),
                b.position, b.exact, b.offset(), b.overshoot, b.overshoot_at, s.steps());
}

/// dam_break_dry at n particles by the MLS scheme: runs to the end, depths non-negative, the
/// front (the fan extrapolated to c = 0 as in the Ritter test of the cases) within 5 %.
inline void check_mls_dry_dam_break(std::size_t n) {
    auto r = make_case<ShallowWaterSimulation>("dam_break_dry", {count(n)}, "mls");
    ASSERT_NO_THROW(advance(r, r.t_end)) << "N = " << n;
    const Solver &s = r.typed().solver();
    const Real g = 9.81, cl = std::sqrt(g), exact = 2 * cl * r.t_end;
    Real sx = 0, sy = 0, sxx = 0, sxy = 0, cnt = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        EXPECT_GE(s.h()[i], 0);
        const Real c = std::sqrt(g * s.h()[i]);
        if (c < 0.1 * cl || c > 0.6 * cl) continue;
        sx += s.x()[i], sy += c, sxx += s.x()[i] * s.x()[i], sxy += s.x()[i] * c, cnt += 1;
    }
    ASSERT_GT(cnt, 5);
    const Real slope = (cnt * sxy - sx * sy) / (cnt * sxx - sx * sx);
    const Real front = -(sy - slope * sx) / cnt / slope;
    EXPECT_NEAR(front / exact, 1, 0.05) << "N = " << n;
    std::printf("mls dam_break_dry N=%zu: depth L1 %.4e, front (extrapolated) %.5f, leading "
                "particle %.5f, exact %.5f\n",
                n, depth_l1(*r.sim), front, s.x().back(), exact);
}

} // namespace particula::shallow_water::checks
