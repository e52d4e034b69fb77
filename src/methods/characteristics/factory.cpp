// Reads a continuity case and builds the characteristic particle run.
#include "particula/methods/characteristics/factory.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "particula/methods/characteristics/simulation.hpp"

namespace particula::characteristics {

namespace {

// Probe points for the checks on the user's expressions: the domain ends and a few interior
// points that avoid the special values a simple formula tends to have.
std::vector<Real> probe_points(const Domain &d) {
    std::vector<Real> p;
    const int n = 17;
    for (int i = 0; i < n; ++i) p.push_back(d.xmin + d.length() * (Real(i) + 0.37) / n);
    return p;
}

} // namespace

std::unique_ptr<Simulation> make_characteristics(io::Config &cfg) {
    Settings st;
    st.domain.xmin = cfg.real("domain.xmin");
    st.domain.xmax = cfg.real("domain.xmax");
    if (!(st.domain.xmax > st.domain.xmin))
        cfg.fail("domain.xmax",
                 fmt::format("must be greater than domain.xmin = {}", st.domain.xmin));
    st.domain.periodic = cfg.boolean("domain.periodic", false);
    st.count = std::size_t(cfg.integer("particles.count", std::nullopt, io::Bounds::at_least(2)));

    const expr::Expression v = cfg.expression("velocity.v", {"x"});
    std::optional<expr::Expression> dv;
    if (cfg.has("velocity.dv")) dv = cfg.expression("velocity.dv", {"x"});
    const expr::Expression rho0 = cfg.expression("initial.rho", {"x"}, "1");

    const std::string integrator = cfg.choice("time.integrator", {"rk4", "rk2"}, "rk4");
    st.scheme = integrator == "rk2" ? integrators::Scheme::rk2_midpoint : integrators::Scheme::rk4;
    if (cfg.has("time.dt") && cfg.has("time.steps"))
        cfg.fail("time.steps", "give either time.dt or time.steps, not both");
    if (cfg.has("time.steps")) {
        const auto steps = cfg.integer("time.steps", std::nullopt, io::Bounds::at_least(1));
        const Real t_end = cfg.real("time.end", std::nullopt, io::Bounds::positive());
        st.dt = t_end / Real(steps);
    } else {
        st.dt = cfg.real("time.dt", 0.01, io::Bounds::positive());
    }

    const Domain d = st.domain;
    // On a periodic domain the expressions are read as their periodic extension from
    // [xmin, xmax); positions stay unwrapped, so v and rho0 wrap their argument.
    const auto wrap = [d](Real x) {
        if (!d.periodic) return x;
        const Real L = d.length();
        const Real y = x - d.xmin;
        return d.xmin + (y - L * std::floor(y / L));
    };
    VelocityField velocity;
    if (dv)
        velocity = [v, dv = *dv, wrap](Real x) {
            const Real xw = wrap(x);
            return VelocitySample{v(xw), dv(xw)};
        };
    else
        velocity = [v, wrap](Real x) {
            const expr::Jet j = v.jet(wrap(x));
            return VelocitySample{j[0], j[1]};
        };
    ScalarField density = [rho0, wrap](Real x) { return rho0(wrap(x)); };

    // Always-on checks of the expressions, with messages naming the key.
    const auto probes = probe_points(d);
    for (Real x : probes) {
        const expr::Jet j = v.jet(x);
        if (!std::isfinite(j[0]) || !std::isfinite(j[1]))
            cfg.fail("velocity.v", fmt::format("v or v' is not finite at x = {}", x));
        if (dv) {
            const Real user = (*dv)(x);
            if (!(std::abs(user - j[1]) <= 1e-8 * (1 + std::abs(j[1]))))
                cfg.fail("velocity.dv",
                         fmt::format("is not the derivative of velocity.v: at x = {} it gives "
                                     "{} but d/dx of velocity.v is {}",
                                     x, user, j[1]));
        }
        if (!std::isfinite(rho0(x)))
            cfg.fail("initial.rho", fmt::format("is not finite at x = {}", x));
    }
    if (d.periodic) {
        const Real a = v(d.xmin), b = v(d.xmax);
        if (!(std::abs(a - b) <= 1e-9 * (1 + std::max(std::abs(a), std::abs(b)))))
            cfg.fail("velocity.v",
                     fmt::format("must be periodic on a periodic domain: v(xmin) = {} but "
                                 "v(xmax) = {}",
                                 a, b));
    }
    return std::make_unique<CharacteristicSimulation>(st, std::move(velocity), std::move(density));
}

} // namespace particula::characteristics
