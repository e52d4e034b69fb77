#pragma once
// Leapfrog kick-drift-kick with predicted velocities, energies and smoothing lengths, and the
// time-step criteria: CFL on the signal velocity and the force criterion.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "engine/boundaries.hpp"
#include "engine/common.hpp"
#include "engine/particles.hpp"
#include "particula/methods/sph/settings.hpp"

namespace particula::sph::engine {

/// dt_i = min(C h / v_sig, f sqrt(h / |a|)).
template <int D>
inline Real particle_time_step(const Settings &set, Real h, Real vsig_max, const Vec<D> &acc) {
    Real dti = set.cfl * h / vsig_max;
    const Real amag = norm(acc);
    if (amag > 0) dti = std::min(dti, set.force_factor * std::sqrt(h / amag));
    return dti;
}

/// The next step from t: dt_next capped at dt_max, landing exactly on t_stop, the last two
/// steps before it split evenly so that no sliver is left.
inline Real step_length(Real t, Real t_stop, Real dt_next, Real dt_max) {
    Real dt = std::min(dt_next, dt_max);
    if (t + dt >= t_stop)
        dt = t_stop - t;
    else if (t + 2 * dt > t_stop)
        dt = Real(0.5) * (t_stop - t);
    return dt;
}

/// Kick by dt/2 to the half step, drift by dt, and predict v, e at the end of the step for the
/// velocity-dependent (dissipative) forces; h follows dh/dt = h div v / D (from rho h^D =
/// const), so that the h-rho solve usually accepts its first guess.
template <int D>
void kick_drift(Particles<D> &p, std::size_t n, Real dt, bool evolve_e,
                const Boundaries<D> &boundaries) {
    const Real half = Real(0.5) * dt;
    p.v_half.resize(n);
    p.e_half.resize(n);
    const bool predict_h = p.divv.size() == n;
    const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) num_threads(light_loop_threads(n))
    for (std::ptrdiff_t ii = 0; ii < count; ++ii) {
        const auto i = std::size_t(ii);
        p.v_half[i] = p.v[i] + half * p.a[i];
        p.e_half[i] = evolve_e ? p.e[i] + half * p.de[i] : p.e[i];
        p.x[i] += dt * p.v_half[i];
        if (predict_h) p.h[i] *= std::exp(dt * p.divv[i] / Real(D));
        p.v[i] = p.v_half[i] + half * p.a[i];
        p.e[i] = evolve_e ? std::max(p.e_half[i] + half * p.de[i], Real(0)) : p.e[i];
        boundaries.reflect(p.x[i], p.v[i], p.v_half[i]);
    }
}

/// After the first density sum and forces of the n real particles: the rates the first step
/// starts from (drho/dt = -rho div v with the continuity equation; the div v the Cullen-Dehnen
/// switch differentiates in time).  Returns whether rho follows the continuity equation.
template <int D>
bool start_rates(const Settings &set, Particles<D> &p, std::size_t n) {
    const bool continuity = set.density == Density::continuity;
    if (continuity) {
        p.drho.resize(n);
        for (std::size_t i = 0; i < n; ++i) p.drho[i] = -p.rho[i] * p.omega[i] * p.divv[i];
    }
    if (set.viscosity_switch == ViscositySwitch::cullen_dehnen)
        p.divv_old.assign(p.divv.begin(), p.divv.end());
    return continuity;
}

/// With the continuity equation: rho to the half step and predicted at the end of the step
/// (as e is), from the last drho/dt.
template <int D>
void predict_density(Particles<D> &p, std::size_t n, Real dt) {
    const Real half = Real(0.5) * dt;
    p.rho_half.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        p.rho_half[i] = p.rho[i] + half * p.drho[i];
        p.rho[i] = p.rho_half[i] + half * p.drho[i];
    }
}

/// The closing kick of rho with the new drho/dt.
template <int D>
void kick_density(Particles<D> &p, std::size_t n, Real dt) {
    const Real half = Real(0.5) * dt;
    for (std::size_t i = 0; i < n; ++i) p.rho[i] = p.rho_half[i] + half * p.drho[i];
}

/// The closing kick from the half step with the new accelerations and energy rates.
template <int D>
void kick(Particles<D> &p, std::size_t n, Real dt, bool evolve_e) {
    const Real half = Real(0.5) * dt;
    const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) num_threads(light_loop_threads(n))
    for (std::ptrdiff_t ii = 0; ii < count; ++ii) {
        const auto i = std::size_t(ii);
        p.v[i] = p.v_half[i] + half * p.a[i];
        if (evolve_e) p.e[i] = p.e_half[i] + half * p.de[i];
    }
}

} // namespace particula::sph::engine
