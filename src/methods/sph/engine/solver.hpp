#pragma once
// SPH for the compressible Euler equations: the engine, templated on the dimension D, the
// kernel K and the neighbour search S (particula::neighbours::CellList<D> in the library).
// The parts: particles.hpp (the columns), boundaries.hpp (walls and mirror particles),
// neighbour_cache.hpp (cell lists, walk order, kept and Verlet lists), density.hpp (the h-rho
// solve), eos.hpp, forces.hpp (the pair loop), switches.hpp (viscosity and conductivity
// switches), time_step.hpp (leapfrog kick-drift-kick) and time_bins.hpp (individual steps).
// See docs/methods/sph.md.
//
// Every loop is a gather: particle i sums over its neighbours j and writes only its own
// entries, so results do not depend on the number of threads.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <omp.h>

#include "engine/boundaries.hpp"
#include "engine/common.hpp"
#include "engine/density.hpp"
#include "engine/eos.hpp"
#include "engine/finite.hpp"
#include "engine/forces.hpp"
#include "engine/neighbour_cache.hpp"
#include "engine/particles.hpp"
#include "engine/switches.hpp"
#include "engine/time_bins.hpp"
#include "engine/time_step.hpp"
#include "particula/core/box.hpp"
#include "particula/core/error.hpp"
#include "particula/core/particle_check.hpp"
#include "particula/core/vec.hpp"
#include "particula/kernels/kernels.hpp"
#include "particula/methods/sph/settings.hpp"
#include "particula/neighbours/cell_list.hpp"

namespace particula::sph {

using engine::StepStats;

template <int D, class K, class S>
class Solver {
public:
    /// Checks the initial data (InputError) and computes the first densities and forces.
    Solver(InitialData<D> init, const Settings &settings);

    // --- state -----------------------------------------------------------------------
    std::size_t size() const { return m_n; }
    Real time() const { return m_t; }
    long steps() const { return m_step; }
    const Box<D> &box() const { return m_box; }
    const Settings &settings() const { return m_set; }
    std::span<const Vec<D>> x() const { return {m_p.x.data(), m_n}; }
    std::span<const Vec<D>> v() const { return {m_p.v.data(), m_n}; }
    std::span<const Real> m() const { return {m_p.m.data(), m_n}; }
    std::span<const Real> e() const { return {m_p.e.data(), m_n}; }
    std::span<const Real> rho() const { return {m_p.rho.data(), m_n}; }
    std::span<const Real> h() const { return {m_p.h.data(), m_n}; }
    std::span<const Real> p() const { return {m_p.p.data(), m_n}; }
    std::span<const Real> omega() const { return {m_p.omega.data(), m_n}; }
    std::span<const Real> alpha() const { return {m_p.alpha.data(), m_n}; }
    std::span<const Real> alpha_u() const { return {m_p.alpha_u.data(), m_n}; }
    std::span<const Vec<D>> acceleration() const { return {m_p.a.data(), m_n}; }
    std::span<const Real> energy_rate() const { return {m_p.de.data(), m_n}; }
    std::span<const ParticleId> ids() const { return {m_p.id.data(), m_n}; }
    /// The velocities, to be changed between steps: the next step's kick starts from them.
    std::span<Vec<D>> velocities() { return {m_p.v.data(), m_n}; }
    Real next_dt() const { return m_dt_next; }
    const StepStats &stats() const { return m_stats; }
    /// Individual steps: particles per time-step bin (empty with a global step).
    std::vector<std::size_t> bin_counts() const { return m_bins.histogram(m_p, m_n); }
    /// Particle updates (density and forces of one particle) since the start.
    std::size_t updates() const { return m_updates; }
    /// Verlet lists rebuilt one by one in steps of the active particles, since the start.
    std::size_t lists_refreshed() const { return m_lists_refreshed; }

    Real total_mass() const;
    Vec<D> total_momentum() const;
    Real kinetic_energy() const;
    Real thermal_energy() const;

    /// One leapfrog kick-drift-kick step, never past t_stop; returns the time advanced.  With
    /// individual steps one step of the active particles: the first of a block starts the
    /// block (ending at t_stop at the latest, every particle synchronised there), and the
    /// calls inside it must not stop before its end (RunError).
    Real step(Real t_stop);

    /// Checkpoints (solver_state.hpp): every particle column, the Verlet lists, the clock and
    /// the flags that decide the next step; the rest is rebuilt in every step.
    void save_state(io::StateWriter &w) const;
    void load_state(io::StateReader &r);

private:
    Real global_step(Real t_stop);
    /// Individual steps: one step of the active particles, from one tick of the block to the
    /// next at which a step ends.
    void sub_step();
    /// Calls f(j) for the real particle behind every neighbour j of i in the last force loop
    /// that computed i (individual steps).
    template <class F>
    void for_each_neighbour(std::size_t i, F &&f) const;
    void check_initial() const;
    /// Densities, forces and time-step criteria of every particle, or (all_active false) of
    /// those marked active.
    void compute_forces(bool all_active = true);
    /// How this step finds rho and h (see engine::DensityMode).
    engine::DensityMode density_mode() const;
    /// Densities and h of every real particle, with as many passes of mirror particles as the
    /// growth of h asks; the particles are reordered by cell first when that is due.
    void solve_density(engine::DensityMode mode, bool all_active);
    /// The given h of every real particle: the fixed one, or eta (m/rho)^(1/D).
    void set_h();
    /// Pressure, sound speed and the viscosity parameter times the Balsara factor.
    void thermodynamics();
    void sort_by_cell();
    const char *bad_field(std::size_t i) const;
    /// A finite particle that is not physical: outside a wall, a density <= 0.
    std::optional<ParticleFault> physical_fault(std::size_t i) const;
    void check_finite() const;

    Settings m_set;
    Box<D> m_box;
    engine::Boundaries<D> m_boundaries;
    engine::EquationOfState m_eos;
    std::size_t m_n = 0; ///< real particles; entries beyond are mirror particles
    engine::Particles<D> m_p;
    std::vector<std::size_t> m_source; ///< the real particle behind each entry
    std::vector<engine::PairData<D>> m_pair;
    engine::NeighbourCache<D, S> m_cache;
    Real m_t = 0;
    Real m_dt_next = 0;
    long m_step = 0;
    bool m_sort_pending = true;
    bool m_rho_evolved = false; ///< rho follows the continuity equation (after the first sum)
    Real m_h_fixed = 0;
    StepStats m_stats;
    engine::TimeBins<D> m_bins;
    std::size_t m_updates = 0, m_lists_refreshed = 0;
    std::size_t m_sorted_at = 0; ///< m_updates at the last reordering
    std::size_t m_sorts = 0;     ///< reorderings since the start
};

template <int D, class K, class S>
Solver<D, K, S>::Solver(InitialData<D> init, const Settings &settings)
    : m_set(settings), m_box(init.box), m_boundaries(init.box, init.boundary), m_eos(settings),
      m_bins(m_set) {
    m_n = init.x.size();
    if (m_n == 0) throw InputError("sph: the initial data holds no particles");
    if (init.v.size() != m_n || init.m.size() != m_n || init.e.size() != m_n ||
        init.h.size() != m_n)
        throw InputError("sph: initial arrays of different lengths");
    for (int a = 0; a < D; ++a)
        if ((init.boundary[std::size_t(a)] == Boundary::periodic) != m_box.periodic[std::size_t(a)])
            throw InputError("sph: box periodicity and boundary kinds disagree");
    engine::adopt(m_p.x, std::move(init.x));
    engine::adopt(m_p.v, std::move(init.v));
    engine::adopt(m_p.m, std::move(init.m));
    engine::adopt(m_p.e, std::move(init.e));
    engine::adopt(m_p.h, std::move(init.h));
    m_p.id.resize(m_n);
    std::iota(m_p.id.begin(), m_p.id.end(), ParticleId(1));
    check_initial();
    m_p.alpha.assign(m_n, m_set.viscosity_switch == ViscositySwitch::none ? m_set.alpha
                                                                          : m_set.alpha_min);
    m_p.divv_old.assign(m_n, 0);
    m_p.alpha_u.assign(m_n, m_set.conductivity_switch ? Real(0) : m_set.alpha_u);
    m_h_fixed = m_set.h_fixed;
    if (m_set.smoothing == SmoothingLength::fixed && !(m_h_fixed > 0)) {
        // The fixed h from the initial adaptive solve.
        solve_density(engine::DensityMode::adaptive, true);
        m_h_fixed = engine::median_h(m_p, m_n);
    }
    compute_forces(); // the first density by summation, also with the continuity equation
    m_rho_evolved = engine::start_rates(m_set, m_p, m_n);
    check_finite();
}

template <int D, class K, class S>
void Solver<D, K, S>::check_initial() const {
    for (std::size_t i = 0; i < m_n; ++i) {
        if (!m_box.contains(m_p.x[i]))
            throw InputError(
                fmt::format("sph: particle {} at {} lies outside the box", i + 1, m_p.x[i][0]));
        if (!(m_p.m[i] > 0) || !std::isfinite(m_p.m[i]))
            throw InputError(
                fmt::format("sph: particle {} has mass {} (must be > 0)", i + 1, m_p.m[i]));
        if (m_eos.evolves_energy() && (!(m_p.e[i] >= 0) || !std::isfinite(m_p.e[i])))
            throw InputError(
                fmt::format("sph: particle {} has internal energy {} (must be finite and >= 0)",
                            i + 1, m_p.e[i]));
        if (!(m_p.h[i] > 0) || !std::isfinite(m_p.h[i]))
            throw InputError(fmt::format("sph: particle {} has smoothing length {} (must be > 0)",
                                         i + 1, m_p.h[i]));
        for (int a = 0; a < D; ++a)
            if (!std::isfinite(m_p.v[i][a]))
                throw InputError(fmt::format("sph: particle {} has a non-finite velocity", i + 1));
    }
}

template <int D, class K, class S>
Real Solver<D, K, S>::total_mass() const {
    Real s = 0;
    for (std::size_t i = 0; i < m_n; ++i) s += m_p.m[i];
    return s;
}

template <int D, class K, class S>
Vec<D> Solver<D, K, S>::total_momentum() const {
    Vec<D> s{};
    for (std::size_t i = 0; i < m_n; ++i) s += m_p.m[i] * m_p.v[i];
    return s;
}

template <int D, class K, class S>
Real Solver<D, K, S>::kinetic_energy() const {
    Real s = 0;
    for (std::size_t i = 0; i < m_n; ++i) s += Real(0.5) * m_p.m[i] * norm2(m_p.v[i]);
    return s;
}

template <int D, class K, class S>
Real Solver<D, K, S>::thermal_energy() const {
    Real s = 0;
    for (std::size_t i = 0; i < m_n; ++i) s += m_p.m[i] * m_p.e[i];
    return s;
}

template <int D, class K, class S>
Real Solver<D, K, S>::step(Real t_stop) {
    if (!(t_stop > m_t)) return 0;
    if (m_set.time_steps == TimeSteps::global || m_rho_evolved) return global_step(t_stop);
    if (!m_bins.open())
        m_bins.start(m_p, m_n, m_t, t_stop, m_eos.evolves_energy(),
                     [this](std::size_t i, auto &&f) { for_each_neighbour(i, f); });
    else if (t_stop < m_bins.end())
        throw RunError(fmt::format("sph: with individual time steps a step cannot stop at t = "
                                   "{} inside the block that ends at t = {}; step on to it",
                                   t_stop, m_bins.end()));
    const Real t0 = m_t;
    sub_step();
    return m_t - t0;
}

template <int D, class K, class S>
void Solver<D, K, S>::sub_step() {
    const bool evolve_e = m_eos.evolves_energy();
    m_bins.drift(m_p, m_n, m_bins.advance(m_p, m_n), evolve_e, m_boundaries);
    m_t = m_bins.time();
    ++m_step;
    // Reordered after as many particle updates as sort_every global steps make.
    if (m_set.sort_every > 0 && m_updates - m_sorted_at >= std::size_t(m_set.sort_every) * m_n)
        m_sort_pending = true;
    const std::size_t active = m_bins.mark_active(m_p, m_n);
    const std::size_t sorts = m_sorts;
    compute_forces(active == m_n);
    if (m_sorts != sorts) m_bins.relist(m_p, m_n);
    m_bins.finish_steps(m_p, evolve_e);
    engine::update_switches<D, K>(m_set, m_p, m_n, [this](std::size_t i) {
        return m_p.active[i] ? m_bins.step_of(m_p, i) : Real(0);
    });
    if (m_bins.open())
        m_bins.restart_active(m_p, m_n, evolve_e, m_boundaries,
                              [this](std::size_t i, auto &&f) { for_each_neighbour(i, f); });
    check_finite();
}

template <int D, class K, class S>
template <class F>
void Solver<D, K, S>::for_each_neighbour(std::size_t i, F &&f) const {
    for (const std::size_t j : m_cache.force_neighbours(i)) f(j < m_n ? j : m_source[j]);
}

template <int D, class K, class S>
Real Solver<D, K, S>::global_step(Real t_stop) {
    const Real dt = engine::step_length(m_t, t_stop, m_dt_next, m_set.dt_max);
    const bool evolve_e = m_eos.evolves_energy();
    engine::kick_drift(m_p, m_n, dt, evolve_e, m_boundaries);
    if (m_rho_evolved) engine::predict_density(m_p, m_n, dt);
    m_t = (m_t + dt >= t_stop) ? t_stop : m_t + dt;
    ++m_step;
    if (m_set.sort_every > 0 && m_step % m_set.sort_every == 0) m_sort_pending = true;
    compute_forces();
    engine::kick(m_p, m_n, dt, evolve_e);
    if (m_rho_evolved) {
        engine::kick_density(m_p, m_n, dt);
        set_h(); // h of the closing density (the forces used the predicted one)
    }
    engine::update_switches<D, K>(m_set, m_p, m_n, [dt](std::size_t) { return dt; });
    check_finite();
    return dt;
}

template <int D, class K, class S>
void Solver<D, K, S>::compute_forces(bool all_active) {
    m_stats.ghost_passes = 0;
    m_stats.search_seconds = m_stats.density_seconds = m_stats.force_seconds = 0;
    m_stats.lists_rebuilt = m_stats.lists_reused = false;
    m_stats.lists_refreshed = 0;
    solve_density(density_mode(), all_active);
    thermodynamics();
    engine::copy_to_ghosts<engine::ghost_after_density>(m_p, m_n, m_source);
    engine::ForceLoop<D, K, S> forces(m_set, m_box, m_p, m_cache, m_pair, m_n);
    m_dt_next = forces.run(engine::median_h(m_p, m_n), m_stats, 0,
                           m_set.time_steps == TimeSteps::individual);
    m_stats.active = m_cache.walk_size();
    m_updates += m_stats.active;
    m_lists_refreshed += m_stats.lists_refreshed;
    engine::drop_ghosts(m_p, m_n);
}

template <int D, class K, class S>
engine::DensityMode Solver<D, K, S>::density_mode() const {
    if (m_rho_evolved) return engine::DensityMode::continuity;
    if (m_set.smoothing == SmoothingLength::fixed) return engine::DensityMode::summation_at_h;
    return engine::DensityMode::adaptive;
}

template <int D, class K, class S>
void Solver<D, K, S>::set_h() {
    const bool fixed = m_set.smoothing == SmoothingLength::fixed;
    for (std::size_t i = 0; i < m_n; ++i)
        m_p.h[i] =
            engine::h_of_density(fixed, m_h_fixed, m_set.eta, m_p.m[i], m_p.rho[i], m_p.h[i], D);
}

template <int D, class K, class S>
void Solver<D, K, S>::solve_density(engine::DensityMode mode, bool all_active) {
    const Real support = K::support;
    const bool has_walls = m_boundaries.has_walls();
    engine::drop_ghosts(m_p, m_n);
    if (mode != engine::DensityMode::adaptive) set_h();
    Real hmax = engine::max_h(m_p, m_n);
    // Cells sized for the bulk of the particles; the few with a much larger h (the hot bubble
    // of a blast) query more cells, and are found by the others through a second grid, so
    // that they do not inflate every particle's search.
    const Real h_cell = engine::median_h(m_p, m_n);
    // The h solve may grow h by this much before the neighbour structures are rebuilt.
    Real growth = Real(1.5);
    for (int pass = 0;; ++pass) {
        const Real search_h = growth * hmax;
        if (has_walls)
            m_boundaries.make_ghosts(m_p, m_n, support * search_h, m_source);
        else
            m_source.clear();
        const double t_search = omp_get_wtime();
        m_cache.grid.build(std::span<const Vec<D>>(m_p.x.data(), m_p.x.size()), m_box,
                           support * Real(1.1) * h_cell);
        m_stats.search_seconds += omp_get_wtime() - t_search;
        if (m_sort_pending && pass == 0) {
            m_sort_pending = false;
            engine::drop_ghosts(m_p, m_n);
            sort_by_cell();
            --pass;
            continue;
        }
        const double t_density = omp_get_wtime();
        engine::DensitySolve<D, K, S>(m_set, m_box, m_p, m_cache, m_n)
            .run(mode, search_h, h_cell, m_stats, m_step, m_t, all_active);
        m_stats.density_seconds += omp_get_wtime() - t_density;
        ++m_stats.ghost_passes;
        const Real new_max = engine::max_h(m_p, m_n);
        if (new_max < search_h * Real(0.999)) break;
        if (pass > 20) throw RunError("sph: the smoothing lengths grow without bound");
        hmax = new_max;
        growth *= 2;
        engine::drop_ghosts(m_p, m_n);
    }
}

template <int D, class K, class S>
void Solver<D, K, S>::thermodynamics() {
    const std::size_t total = m_p.x.size();
    m_p.p.resize(total);
    m_p.c.resize(total);
    m_p.visc.resize(total);
    const bool balsara = m_set.balsara && D > 1;
    const auto n = static_cast<std::ptrdiff_t>(m_n);
#pragma omp parallel for schedule(static) num_threads(engine::light_loop_threads(m_n))
    for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
        const auto i = std::size_t(ii);
        m_p.p[i] = m_eos.pressure(m_p.rho[i], m_p.e[i]);
        m_p.c[i] = m_eos.sound_speed_of(m_p.rho[i], m_p.p[i]);
        const Real b =
            balsara ? engine::balsara_factor(m_p.divv[i], m_p.curlv[i], m_p.c[i], m_p.h[i]) : 1;
        m_p.visc[i] = m_p.alpha[i] * b;
    }
}

template <int D, class K, class S>
void Solver<D, K, S>::sort_by_cell() {
    const auto &order = m_cache.grid.sorted_order();
    std::vector<std::size_t> perm;
    perm.reserve(m_n);
    for (std::size_t k : order)
        if (k < m_n) perm.push_back(k);
    if (perm.size() != m_n) return;
    m_cache.invalidate();
    engine::reorder(m_p, perm, engine::light_loop_threads(m_n));
    m_sorted_at = m_updates;
    ++m_sorts;
}

template <int D, class K, class S>
const char *Solver<D, K, S>::bad_field(std::size_t i) const {
    return engine::bad_field(m_p, i);
}

template <int D, class K, class S>
void Solver<D, K, S>::check_finite() const {
    // The lowest index with a bad value, so that the message does not depend on threads.
    std::size_t first = m_n;
    const auto n = static_cast<std::ptrdiff_t>(m_n);
#pragma omp parallel for schedule(static) reduction(min                                            \
                                                    : first)                                       \
    num_threads(engine::light_loop_threads(m_n))
    for (std::ptrdiff_t ii = 0; ii < n; ++ii)
        if (bad_field(std::size_t(ii)) != nullptr) first = std::min(first, std::size_t(ii));
    if (first < m_n)
        throw RunError(fmt::format("sph: non-finite {} of particle {} at step {}, t = {}",
                                   bad_field(first), m_p.id[first], m_step, m_t));
    if (!std::isfinite(m_dt_next) || !(m_dt_next > 0))
        throw RunError(fmt::format("sph: non-finite time step at step {}, t = {}", m_step, m_t));
    check_particles("sph", m_n, std::size_t(m_step), m_t,
                    [this](std::size_t i) { return physical_fault(i); });
}

template <int D, class K, class S>
std::optional<ParticleFault> Solver<D, K, S>::physical_fault(std::size_t i) const {
    return engine::physical_fault(m_p, i, m_box, m_boundaries);
}

} // namespace particula::sph

#include "engine/solver_state.hpp"

namespace particula::sph {

// The solvers with the cubic spline on the cell list are compiled once, in solver_cubic.cpp
// (the tests and benchmarks use them); the other kernels where the method is built.
extern template class Solver<1, kernels::CubicSpline<1>, neighbours::CellList<1>>;
extern template class Solver<2, kernels::CubicSpline<2>, neighbours::CellList<2>>;
extern template class Solver<3, kernels::CubicSpline<3>, neighbours::CellList<3>>;

} // namespace particula::sph
