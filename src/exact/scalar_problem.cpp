#include "particula/exact/scalar_problem.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace particula::exact {

namespace {
Real offset(Real x) { return Real(1e-12) * (1 + std::abs(x)); }
} // namespace

Real ScalarProblem::left_limit(Real x) const {
    for (Real j : jumps)
        if (j == x) return u0(x - offset(x));
    return u0(x);
}

Real ScalarProblem::right_limit(Real x) const {
    for (Real j : jumps)
        if (j == x) return u0(x + offset(x));
    return u0(x);
}

Real ScalarProblem::exact(Real x, Real t) const {
    if (riemann) return riemann->value(x, t);
    if (lax_oleinik) return lax_oleinik->value(x, t);
    return NAN;
}

std::vector<Real> ScalarProblem::exact_shocks(Real t) const {
    std::vector<Real> out;
    if (riemann) {
        for (Real s : riemann->shocks(t))
            if (s > xmin && s < xmax) out.push_back(s);
    } else if (lax_oleinik) {
        out = lax_oleinik->shocks(t, xmin, xmax, 4000);
    }
    if (t <= 0)
        for (Real j : jumps)
            if (j > xmin && j < xmax) out.push_back(j);
    std::sort(out.begin(), out.end());
    return out;
}

ScalarProblem read_scalar_problem(io::Config &cfg) {
    ScalarProblem p;
    const std::string spec = cfg.string("equation.flux", "burgers");
    try {
        const Real a =
            spec == "buckley_leverett" ? cfg.real("equation.a", 0.5, io::Bounds::positive()) : 0.5;
        p.flux = flux::Flux::from_spec(spec, a);
    } catch (const InputError &e) {
        cfg.fail("equation.flux", e.what());
    }
    p.xmin = cfg.real("domain.xmin");
    p.xmax = cfg.real("domain.xmax");
    if (!(p.xmax > p.xmin))
        cfg.fail("domain.xmax", fmt::format("must be greater than domain.xmin = {}", p.xmin));
    const bool periodic = cfg.boolean("domain.periodic", false);
    if (periodic) {
        p.left = p.right = ScalarBoundary::periodic;
    } else {
        auto side = [&](const char *key) {
            const std::string b = cfg.choice(key, {"open", "outflow", "inflow"}, "open");
            return b == "inflow"    ? ScalarBoundary::inflow
                   : b == "outflow" ? ScalarBoundary::outflow
                                    : ScalarBoundary::open;
        };
        p.left = side("domain.left");
        p.right = side("domain.right");
    }

    const std::string kind = cfg.choice("initial.kind", {"expression", "riemann"}, "expression");
    const Real xmin = p.xmin, L = p.length();
    auto wrap = [periodic, xmin, L](Real x) {
        return periodic ? xmin + (x - xmin - L * std::floor((x - xmin) / L)) : x;
    };
    if (kind == "riemann") {
        const Real ul = cfg.real("initial.left");
        const Real ur = cfg.real("initial.right");
        const Real x0 = cfg.real("initial.x0", Real(0.5) * (p.xmin + p.xmax));
        if (!(x0 > p.xmin && x0 < p.xmax))
            cfg.fail("initial.x0", fmt::format("must lie inside ({}, {})", p.xmin, p.xmax));
        p.u0 = [ul, ur, x0, wrap](Real x) { return wrap(x) < x0 ? ul : ur; };
        p.jumps = {x0};
        p.u_min = std::min(ul, ur);
        p.u_max = std::max(ul, ur);
    } else {
        const expr::Expression e = cfg.expression("initial.u", {"x"});
        p.u0 = [e, wrap](Real x) { return e(wrap(x)); };
        p.jumps = cfg.reals("initial.jumps", std::vector<Real>{});
        std::sort(p.jumps.begin(), p.jumps.end());
        for (Real j : p.jumps)
            if (!(j > p.xmin && j < p.xmax))
                cfg.fail("initial.jumps",
                         fmt::format("jump at x = {} is not inside ({}, {})", j, p.xmin, p.xmax));
        p.u_min = std::numeric_limits<Real>::infinity();
        p.u_max = -p.u_min;
        auto see = [&](Real x, Real v) {
            if (!std::isfinite(v))
                cfg.fail("initial.u", fmt::format("is not finite at x = {} (value {})", x, v));
            p.u_min = std::min(p.u_min, v);
            p.u_max = std::max(p.u_max, v);
        };
        const int n = 4096;
        for (int k = 0; k <= n; ++k) {
            const Real x = p.xmin + L * Real(k) / n;
            see(x, p.u0(x));
        }
        for (Real j : p.jumps) {
            see(j, p.left_limit(j));
            see(j, p.right_limit(j));
        }
    }
    if (!periodic) {
        p.left_value = p.left == ScalarBoundary::inflow
                           ? cfg.real("domain.left_value", p.right_limit(p.xmin))
                           : p.right_limit(p.xmin);
        p.right_value = p.right == ScalarBoundary::inflow
                            ? cfg.real("domain.right_value", p.left_limit(p.xmax))
                            : p.left_limit(p.xmax);
    }

    const std::string ex =
        cfg.choice("exact.kind", {"auto", "riemann", "lax_oleinik", "none"}, "auto");
    const bool inflow = p.left == ScalarBoundary::inflow || p.right == ScalarBoundary::inflow;
    if ((ex == "auto" || ex == "riemann") && kind == "riemann") {
        p.riemann.emplace(p.flux, p.u0(p.xmin), p.u0(p.xmax), p.jumps.front());
    } else if (ex == "riemann") {
        cfg.fail("exact.kind", "\"riemann\" needs initial.kind = \"riemann\"");
    } else if ((ex == "auto" || ex == "lax_oleinik") && kind == "expression" && p.jumps.empty() &&
               !inflow) {
        const flux::Curvature c = p.flux.curvature(p.u_min, p.u_max);
        if (c == flux::Curvature::convex || c == flux::Curvature::concave)
            p.lax_oleinik.emplace(p.flux, p.u0, p.u_min, p.u_max, periodic ? L : 0, p.xmin);
        else if (ex == "lax_oleinik")
            cfg.fail("exact.kind", "\"lax_oleinik\" needs a flux convex or concave on the data");
    } else if (ex == "lax_oleinik") {
        cfg.fail("exact.kind",
                 "\"lax_oleinik\" needs initial data given by an expression without jumps");
    }
    return p;
}

} // namespace particula::exact
