// Reads a continuity case and builds the characteristic particle run.
#include "particula/methods/characteristics/factory.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "particula/methods/characteristics/keys.hpp"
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
    io::KeyReader r(cfg, keys());
    Settings st;
    st.domain.xmin = r.real("domain.xmin");
    st.domain.xmax = r.real("domain.xmax");
    if (!(st.domain.xmax > st.domain.xmin))
        cfg.fail("domain.xmax",
                 fmt::format("must be greater than domain.xmin = {}", st.domain.xmin));
    st.domain.periodic = r.boolean("domain.periodic");
    st.count = std::size_t(r.integer("particles.count"));

    const expr::Expression v = r.expression("velocity.v");
    std::optional<expr::Expression> dv;
    if (r.has("velocity.dv")) dv = r.expression("velocity.dv");
    const expr::Expression rho0 = r.expression("initial.rho");

    st.scheme = r.choice("time.integrator", integrator_names());
    if (r.has("time.dt") && r.has("time.steps"))
        cfg.fail("time.steps", "give either time.dt or time.steps, not both");
    if (r.has("time.steps")) {
        const auto steps = r.integer("time.steps");
        st.dt = r.real("time.end") / Real(steps);
    } else {
        st.dt = r.real("time.dt");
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
        const Real r0 = rho0(x);
        if (!std::isfinite(r0)) cfg.fail("initial.rho", fmt::format("is not finite at x = {}", x));
        if (r0 < 0)
            cfg.fail("initial.rho",
                     fmt::format("is negative at x = {} ({}): a density is >= 0", x, r0));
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
