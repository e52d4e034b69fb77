#pragma once
// Dissipation switches: the Balsara (1995) shear limiter, the time-dependent viscosity of
// Morris & Monaghan (1997) or of Cullen & Dehnen (2010) as simplified by Price et al., PASA 35
// (2018) e031, and the conductivity switch (Price, J. Comput. Phys. 227 (2008) 10040, with the
// rates of SPHENIX, Borrow et al. 2022).
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "engine/common.hpp"
#include "engine/particles.hpp"
#include "particula/methods/sph/settings.hpp"

namespace particula::sph::engine {

/// Balsara's factor |div v| / (|div v| + |curl v| + 1e-4 c/h): 1 in shocks, 0 in shear.
inline Real balsara_factor(Real divv, Real curlv, Real c, Real h) {
    const Real dv = std::abs(divv);
    return dv / (dv + curlv + Real(1e-4) * c / h);
}

/// Advances alpha_u of particle i by dt:
/// d alpha_u/dt = beta_u H |lap u| / sqrt(u) - alpha_u v_sig / H, H = support * h, implicit in
/// the decay so that alpha_u stays in [0, alpha_u max].
template <int D, class K>
void advance_conductivity(const Settings &set, Particles<D> &p, std::size_t i, Real dt) {
    const Real H = K::support * p.h[i];
    const Real src =
        set.conductivity_beta * H * std::abs(p.lapu[i]) / std::sqrt(std::max(p.e[i], Real(1e-300)));
    const Real a = (p.alpha_u[i] + dt * src) / (1 + dt * p.vsig[i] / H);
    p.alpha_u[i] = std::min(a, set.alpha_u);
}

/// Advances the viscosity parameter alpha of particle i by dt with the chosen switch.
template <int D>
void advance_viscosity(const Settings &set, Particles<D> &p, std::size_t i, Real dt) {
    const Real amax = set.alpha, amin = set.alpha_min;
    const Real tau = p.h[i] / (set.decay_length * std::max(p.c[i], Real(1e-300)));
    Real &a = p.alpha[i];
    if (set.viscosity_switch == ViscositySwitch::morris_monaghan) {
        // d alpha/dt = -(alpha - alpha_min)/tau + max(-div v, 0)(alpha_max - alpha),
        // integrated implicitly so that it stays in [alpha_min, alpha_max].
        const Real s = std::max(-p.divv[i], Real(0));
        a = (a + dt * (amin / tau + s * amax)) / (1 + dt * (1 / tau + s));
    } else {
        // The shock indicator is the rate of compression growth.
        const Real ddivv = (p.divv[i] - p.divv_old[i]) / dt;
        const Real A = p.divv[i] < 0 ? std::max(-ddivv, Real(0)) : Real(0);
        const Real h2a = p.h[i] * p.h[i] * A;
        const Real aloc = amax * h2a / (h2a + p.c[i] * p.c[i]);
        if (aloc > a)
            a = aloc;
        else
            a = aloc + (a - aloc) * std::exp(-dt / tau);
        a = std::clamp(a, amin, amax);
        p.divv_old[i] = p.divv[i];
    }
}

/// The time-dependent switches of the n real particles, applied after a step with the new
/// div v and lap u; dt_of(i) is particle i's step (not positive: i did not step).
template <int D, class K, class DtOf>
void update_switches(const Settings &set, Particles<D> &p, std::size_t n, DtOf &&dt_of) {
    const bool conductivity = set.conductivity_switch && set.eos == Eos::ideal;
    const bool viscosity = set.viscosity_switch != ViscositySwitch::none;
    if (!conductivity && !viscosity) return;
    const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) num_threads(light_loop_threads(n))
    for (std::ptrdiff_t ii = 0; ii < count; ++ii) {
        const auto i = std::size_t(ii);
        const Real dt = dt_of(i);
        if (!(dt > 0)) continue;
        if (conductivity) advance_conductivity<D, K>(set, p, i, dt);
        if (viscosity) advance_viscosity<D>(set, p, i, dt);
    }
}

} // namespace particula::sph::engine
