#pragma once
// The SPH engine distributed over MPI ranks.  Each rank holds the particles whose Morton keys
// fall in its range (decomposition.hpp); a step is the engine's (kick-drift, h-rho solve,
// forces, kick) with, in between, the particles that left a rank's range sent to their new
// rank, and the halo (halo.hpp) received before the density loop (positions, velocities,
// masses, identifiers) and refreshed after it (what the force loop reads).
//
// Results do not depend on the number of ranks, bit for bit: on every rank the particles and
// the halo are kept in the order of (Morton key, identifier), a function of the particles
// alone; the cell list reports a cell's particles in that order, so each particle's neighbour
// sums run over the same neighbours in the same order as on one rank.  Every quantity that
// sizes the searches (largest and median h) and the time step are global (exact reductions),
// and totals are summed in identifier order (gather.hpp).
//
// Between rebuilds the particles and the halo stay in one array, in the order of the last
// rebuild, with the engine's Verlet lists over it: only the halo's values travel (positions
// and velocities before the density loop, what the force loop reads after it).  A rebuild
// (migration, a new halo chosen with the reach widened by the Verlet skin, the order by key
// again, new lists) comes when the largest displacement since the last one uses up a quarter
// of the skin or an h has grown by a tenth; both are decided over all ranks, from the
// particles alone, so a run rebuilds at the same steps on any number of ranks.  With walls
// (mirror particles) there are no Verlet lists and every step is a rebuild.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <span>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <mpi.h>
#include <omp.h>

#include "distributed/cell_boxes.hpp"
#include "distributed/columns.hpp"
#include "distributed/comm.hpp"
#include "distributed/decomposition.hpp"
#include "distributed/halo.hpp"
#include "engine/boundaries.hpp"
#include "engine/common.hpp"
#include "engine/density.hpp"
#include "engine/eos.hpp"
#include "engine/finite.hpp"
#include "engine/forces.hpp"
#include "engine/neighbour_cache.hpp"
#include "engine/particles.hpp"
#include "engine/switches.hpp"
#include "engine/time_step.hpp"
#include "particula/core/box.hpp"
#include "particula/core/error.hpp"
#include "particula/core/particle_check.hpp"
#include "particula/io/state.hpp"
#include "particula/methods/sph/settings.hpp"
#include "particula/neighbours/cell_list.hpp"

namespace particula::sph::distributed {

/// Communication of the last step, for the diagnostics and docs/parallel.md.
struct CommStats {
    std::size_t halo = 0;       ///< halo particles received
    std::size_t migrated = 0;   ///< particles that changed rank
    std::size_t bytes_sent = 0; ///< by this rank, all exchanges of the step
    int halo_rounds = 0;        ///< halo exchanges (more than one when a reach was too short)
};

template <int D, class K>
class Solver {
public:
    using Grid = neighbours::CellList<D>;
    /// Morton cells a rank's region is made of (cell_boxes.hpp).
    static constexpr std::size_t cells_per_rank = 32;

    Solver(InitialData<D> init, const Settings &settings);

    std::size_t local_size() const { return m_own; }
    std::size_t global_size() const { return m_total; }
    Real time() const { return m_t; }
    long steps() const { return m_step; }
    const Box<D> &box() const { return m_box; }
    const Settings &settings() const { return m_set; }
    /// This rank's particles are entries own_slot(0), ..., own_slot(local_size() - 1); the
    /// others are the halo.
    const engine::Particles<D> &particles() const { return m_p; }
    std::size_t own_slot(std::size_t k) const { return own(k); }
    Real next_dt() const { return m_dt_next; }
    const engine::StepStats &stats() const { return m_stats; }
    const CommStats &comm() const { return m_comm; }
    /// Largest work of a rank over the mean, measured in the last step.
    Real imbalance() const { return m_imbalance; }
    std::size_t rebalances() const { return m_dec.rebalances(); }

    Real step(Real t_stop);

    /// Checkpoints: this rank's part of the run (its particles and halo in their order, the
    /// Verlet lists over them, what the halo was chosen with, the cuts), so that a solver built
    /// from the same case on as many ranks and loaded continues bit for bit.
    void save_state(io::StateWriter &w) const;
    void load_state(io::StateReader &r);

private:
    void check_initial(const InitialData<D> &init) const;
    void compute_forces();
    engine::DensityMode density_mode() const;
    /// The h-rho solve (with the halo) from the largest h over all ranks, h_max.
    void solve_density(engine::DensityMode mode, Real h_cell, Real h_max);
    void set_h();
    void thermodynamics();
    void check_finite();
    /// Whether this step rebuilds (collective): no halo yet, walls, or the displacement or
    /// the growth of h since the last rebuild passed its bound.
    bool needs_rebuild();
    /// Sends the particles that left this rank's range to their ranks.
    void migrate();
    /// The largest work of a rank over the mean; new cuts where it passes the threshold.
    void measure_balance(bool may_rebalance);
    /// Receives the halo for a density loop with h up to search_h and merges it with this
    /// rank's particles in the order of the keys; `widen` scales the reaches.
    void receive_halo(Real search_h, Real widen, Real h_cell);
    /// Whether the last density loop found every neighbour within the halo received.
    bool halo_covered() const;
    /// The halo's columns of the mask, from their ranks, into their places.
    void refresh_halo(ColumnMask mask);
    /// Back to this rank's particles only, in their order.
    void drop_halo();
    /// The median h of a fixed sample of identifiers and the largest h, over all ranks (one
    /// collective).
    std::pair<Real, Real> global_median_max_h() const;
    Real global_median_h() const { return global_median_max_h().first; }
    Real global_max_h() const;
    /// Where this rank's particle k is: k, or its place among the halo.
    std::size_t own(std::size_t k) const { return m_merged ? m_own_slot[k] : k; }

    Settings m_set;
    Box<D> m_box;
    engine::Boundaries<D> m_boundaries;
    engine::EquationOfState m_eos;
    std::size_t m_total = 0; ///< particles on all ranks
    std::size_t m_own = 0;   ///< this rank's particles
    std::size_t m_n = 0;     ///< this rank's and halo particles (the engine's real ones)
    engine::Particles<D> m_p;
    std::vector<std::size_t> m_source;
    std::vector<engine::PairData<D>> m_pair;
    engine::NeighbourCache<D, Grid> m_cache;
    Decomposition m_dec;
    Exchange m_exchange;
    mutable std::vector<int> m_sample_counts; ///< of the median's sample, per rank
    std::vector<Real> m_h_start;              ///< h before a density loop, to start it again
    std::vector<std::uint64_t> m_work;        ///< per particle of this rank, from the last step
    std::uint64_t m_work_total = 0, m_work_most = 0; ///< over all ranks, the largest of a rank
    Real m_imbalance = 1;
    // The halo: what this rank sent to each rank (its particle numbers before the merge),
    // where its particles and the received ones went in the merged order, the reaches.
    std::vector<std::vector<std::size_t>> m_sent;
    std::vector<std::size_t> m_own_slot, m_halo_slot;
    std::vector<std::size_t> m_halo_from; ///< halo particles received from each rank
    std::vector<int> m_refresh_bytes;     ///< what a refresh receives from each rank
    std::vector<Real> m_h_sent;           ///< h of this rank's particles when the halo was chosen
    std::vector<Vec<D>> m_x_ref;          ///< their positions then
    std::vector<Real> m_reach_of;         ///< density reach (with the skin) of each one's box
    Real m_margin = 1;                    ///< growth of h the halo allows for
    Real m_skin = 0;                      ///< the Verlet skin of the last rebuild (0: no lists)
    Real m_disp = 0;                      ///< largest displacement since, over all ranks
    bool m_merged = false;                ///< the halo is in the arrays
    Real m_t = 0;
    Real m_dt_next = 0;
    long m_step = 0;
    bool m_rho_evolved = false;
    Real m_h_fixed = 0;
    engine::StepStats m_stats;
    CommStats m_comm;
};

template <int D, class K>
Solver<D, K>::Solver(InitialData<D> init, const Settings &settings)
    : m_set(settings), m_box(init.box), m_boundaries(init.box, init.boundary), m_eos(settings) {
    // Mirror particles change every step: with walls no Verlet lists, every step a rebuild.
    if (m_boundaries.has_walls()) m_set.verlet_skin = 0;
    m_cache.max_over_processes = &max_all_n;
    check_initial(init);
    m_total = init.x.size();
    // Every rank read the whole initial data; each starts with an even share of it, then the
    // cuts balance the counts and the particles go to their ranks.
    const auto ranks = std::size_t(world_size()), me = std::size_t(world_rank());
    const std::size_t begin = m_total * me / ranks, end = m_total * (me + 1) / ranks;
    m_own = m_n = end - begin;
    auto take = [&](auto &col, auto &values) {
        col.assign(values.begin() + std::ptrdiff_t(begin), values.begin() + std::ptrdiff_t(end));
    };
    take(m_p.x, init.x);
    take(m_p.v, init.v);
    take(m_p.m, init.m);
    take(m_p.e, init.e);
    take(m_p.h, init.h);
    m_p.id.resize(m_own);
    std::iota(m_p.id.begin(), m_p.id.end(), ParticleId(begin + 1));
    m_p.alpha.assign(m_own, m_set.viscosity_switch == ViscositySwitch::none ? m_set.alpha
                                                                            : m_set.alpha_min);
    m_p.divv_old.assign(m_own, 0);
    m_p.alpha_u.assign(m_own, m_set.conductivity_switch ? Real(0) : m_set.alpha_u);
    m_work.assign(m_own, 1);
    std::vector<std::uint64_t> keys(m_own);
    for (std::size_t i = 0; i < m_own; ++i) keys[i] = morton_key<D>(m_p.x[i], m_box);
    m_dec.template rebalance<D>(keys, m_work);
    migrate();
    m_work.assign(m_own, 1);
    m_h_fixed = m_set.h_fixed;
    // (The fixed h of an adaptive solve, as on one process.)
    if (m_set.smoothing == SmoothingLength::fixed && !(m_h_fixed > 0)) {
        const auto [h_median, h_max] = global_median_max_h();
        solve_density(engine::DensityMode::adaptive, h_median, h_max);
        drop_halo();
        m_h_fixed = global_median_h();
    }
    compute_forces();
    m_rho_evolved = engine::start_rates(m_set, m_p, m_n);
    check_finite();
}

template <int D, class K>
void Solver<D, K>::check_initial(const InitialData<D> &init) const {
    const std::size_t n = init.x.size();
    if (n == 0) throw InputError("sph: the initial data holds no particles");
    if (init.v.size() != n || init.m.size() != n || init.e.size() != n || init.h.size() != n)
        throw InputError("sph: initial arrays of different lengths");
    for (std::size_t i = 0; i < n; ++i) {
        const char *bad = nullptr;
        if (!m_box.contains(init.x[i])) bad = "a position outside the box";
        if (!(init.m[i] > 0) || !std::isfinite(init.m[i])) bad = "a mass that is not > 0";
        if (m_eos.evolves_energy() && (!(init.e[i] >= 0) || !std::isfinite(init.e[i])))
            bad = "an internal energy that is not finite and >= 0";
        if (!(init.h[i] > 0) || !std::isfinite(init.h[i])) bad = "a smoothing length not > 0";
        for (int a = 0; a < D; ++a)
            if (!std::isfinite(init.v[i][a])) bad = "a non-finite velocity";
        if (bad != nullptr) throw InputError(fmt::format("sph: particle {} has {}", i + 1, bad));
    }
}

template <int D, class K>
Real Solver<D, K>::step(Real t_stop) {
    if (!(t_stop > m_t)) return 0;
    const Real dt = engine::step_length(m_t, t_stop, m_dt_next, m_set.dt_max);
    const bool evolve_e = m_eos.evolves_energy();
    // Over the halo too (the arrays stay merged): its values are overwritten from their ranks
    // before they are read.
    engine::kick_drift(m_p, m_n, dt, evolve_e, m_boundaries);
    if (m_rho_evolved) engine::predict_density(m_p, m_n, dt);
    m_t = (m_t + dt >= t_stop) ? t_stop : m_t + dt;
    ++m_step;
    compute_forces();
    engine::kick(m_p, m_n, dt, evolve_e);
    if (m_rho_evolved) {
        engine::kick_density(m_p, m_n, dt);
        set_h();
    }
    engine::update_switches<D, K>(m_set, m_p, m_n, [dt](std::size_t) { return dt; });
    check_finite();
    return dt;
}

template <int D, class K>
void Solver<D, K>::compute_forces() {
    m_stats.ghost_passes = 0;
    m_stats.search_seconds = m_stats.density_seconds = m_stats.force_seconds = 0;
    m_comm = CommStats{};
    const engine::DensityMode mode = density_mode();
    if (mode != engine::DensityMode::adaptive) set_h();
    const bool rebuild = needs_rebuild();
    measure_balance(rebuild);
    if (rebuild) {
        drop_halo();
        migrate();
    } else {
        refresh_halo(column_bit(m_p, m_p.x) | column_bit(m_p, m_p.v));
    }
    const auto [h_cell, h_largest] = global_median_max_h();
    solve_density(mode, h_cell, h_largest);
    thermodynamics();
    refresh_halo(columns_with_role(m_p, engine::ghost_after_density));
    m_comm.halo = m_n - m_own;
    engine::copy_to_ghosts<engine::ghost_after_density>(m_p, m_n, m_source);
    const auto [h_median, h_max] = global_median_max_h();
    engine::ForceLoop<D, K, Grid> forces(m_set, m_box, m_p, m_cache, m_pair, m_n);
    m_dt_next = min_all(forces.run(h_median, m_stats, h_max));
    engine::drop_ghosts(m_p, m_n);
    // The work of each particle for the next balance: its neighbour candidates.
    m_work.resize(m_own);
    for (std::size_t k = 0; k < m_own; ++k) m_work[k] = 1 + m_cache.kept_count(m_own_slot[k]);
}

template <int D, class K>
engine::DensityMode Solver<D, K>::density_mode() const {
    if (m_rho_evolved) return engine::DensityMode::continuity;
    if (m_set.smoothing == SmoothingLength::fixed) return engine::DensityMode::summation_at_h;
    return engine::DensityMode::adaptive;
}

template <int D, class K>
void Solver<D, K>::set_h() {
    const bool fixed = m_set.smoothing == SmoothingLength::fixed;
    for (std::size_t k = 0; k < m_own; ++k) {
        const std::size_t i = own(k);
        m_p.h[i] =
            engine::h_of_density(fixed, m_h_fixed, m_set.eta, m_p.m[i], m_p.rho[i], m_p.h[i], D);
    }
}

template <int D, class K>
void Solver<D, K>::solve_density(engine::DensityMode mode, Real h_cell, Real h_max) {
    const Real support = K::support;
    Real hmax = h_max;
    Real growth = Real(1.5);
    std::vector<Real> &h_start = m_h_start;
    h_start.resize(m_own);
    for (int pass = 0;; ++pass) {
        const Real search_h = growth * hmax;
        for (std::size_t k = 0; k < m_own; ++k) h_start[k] = m_p.h[own(k)];
        for (Real widen = 1;; widen *= 2) {
            if (!m_merged) receive_halo(search_h, widen, h_cell);
            if (m_boundaries.has_walls())
                m_boundaries.make_ghosts(m_p, m_n, support * search_h, m_source);
            else
                m_source.clear();
            const double t_search = omp_get_wtime();
            m_cache.grid.build(std::span<const Vec<D>>(m_p.x.data(), m_p.x.size()), m_box,
                               support * Real(1.1) * h_cell);
            m_stats.search_seconds += omp_get_wtime() - t_search;
            const double t_density = omp_get_wtime();
            // A failure on any rank, and whether the halo covered every gather, in one
            // reduction.
            const bool covered = collectively_all(
                [&] {
                    engine::DensitySolve<D, K, Grid>(m_set, m_box, m_p, m_cache, m_n)
                        .run(mode, search_h, h_cell, m_stats, m_step, m_t);
                },
                [&] { return halo_covered(); });
            m_stats.density_seconds += omp_get_wtime() - t_density;
            if (covered) break;
            // A reach was too short: the same loop again, from the same h, with a wider halo.
            for (std::size_t k = 0; k < m_own; ++k) m_p.h[own(k)] = h_start[k];
            drop_halo();
        }
        ++m_stats.ghost_passes;
        const Real new_max = global_max_h();
        if (new_max < search_h * Real(0.999)) break;
        if (pass > 20) throw RunError("sph: the smoothing lengths grow without bound");
        hmax = new_max;
        growth *= 2;
        engine::drop_ghosts(m_p, m_n);
    }
}

template <int D, class K>
void Solver<D, K>::thermodynamics() {
    m_p.p.resize(m_n);
    m_p.c.resize(m_n);
    m_p.visc.resize(m_n);
    const bool balsara = m_set.balsara && D > 1;
    for (std::size_t k = 0; k < m_own; ++k) {
        const std::size_t i = m_own_slot[k];
        m_p.p[i] = m_eos.pressure(m_p.rho[i], m_p.e[i]);
        m_p.c[i] = m_eos.sound_speed_of(m_p.rho[i], m_p.p[i]);
        const Real b =
            balsara ? engine::balsara_factor(m_p.divv[i], m_p.curlv[i], m_p.c[i], m_p.h[i]) : 1;
        m_p.visc[i] = m_p.alpha[i] * b;
    }
}

template <int D, class K>
void Solver<D, K>::check_finite() {
    // The smallest identifiers with a non-finite value and with a finite one that is not
    // physical (beyond a wall, a density not > 0) on any rank, in one reduction, so that the
    // message does not depend on the ranks; the serial solver's order of the checks.
    constexpr std::uint64_t none = ~std::uint64_t(0);
    std::array<std::uint64_t, 2> first{none, none};
    for (std::size_t k = 0; k < m_own; ++k) {
        const std::size_t i = own(k);
        if (engine::bad_field(m_p, i) != nullptr)
            first[0] = std::min<std::uint64_t>(first[0], m_p.id[i]);
        else if (engine::physical_fault(m_p, i, m_box, m_boundaries))
            first[1] = std::min<std::uint64_t>(first[1], m_p.id[i]);
    }
    MPI_Allreduce(MPI_IN_PLACE, first.data(), 2, MPI_UINT64_T, MPI_MIN, MPI_COMM_WORLD);
    // The rank holding the particle throws; collectively gives every rank its message.
    auto held = [&](std::uint64_t id, auto fail) {
        collectively([&] {
            for (std::size_t k = 0; k < m_own; ++k)
                if (const std::size_t i = own(k); m_p.id[i] == id) fail(i);
        });
    };
    if (first[0] != none)
        held(first[0], [&](std::size_t i) {
            throw RunError(fmt::format("sph: non-finite {} of particle {} at step {}, t = {}",
                                       engine::bad_field(m_p, i), first[0], m_step, m_t));
        });
    if (!std::isfinite(m_dt_next) || !(m_dt_next > 0))
        throw RunError(fmt::format("sph: non-finite time step at step {}, t = {}", m_step, m_t));
    if (first[1] != none)
        held(first[1], [&](std::size_t i) {
            check_particles("sph", 1, std::size_t(m_step), m_t, [&](std::size_t) {
                return engine::physical_fault(m_p, i, m_box, m_boundaries);
            });
        });
}

template <int D, class K>
Real Solver<D, K>::global_max_h() const {
    Real h = 0;
    for (std::size_t k = 0; k < m_own; ++k) h = std::max(h, m_p.h[own(k)]);
    return max_all(h);
}

template <int D, class K>
std::pair<Real, Real> Solver<D, K>::global_median_max_h() const {
    // Every stride-th identifier, whichever rank holds it: the same sample on any ranks; and
    // after each rank's share its largest h.
    const std::size_t stride = std::max<std::size_t>(1, m_total / 4096);
    std::vector<Real> mine;
    Real h_max = 0;
    for (std::size_t k = 0; k < m_own; ++k) {
        if ((m_p.id[own(k)] - 1) % stride == 0) mine.push_back(m_p.h[own(k)]);
        h_max = std::max(h_max, m_p.h[own(k)]);
    }
    mine.push_back(h_max);
    // Each rank's share of the sample changes only with its particles (migration).
    std::vector<int> &counts = m_sample_counts;
    const int count = int(mine.size());
    if (counts.empty()) {
        counts.resize(static_cast<std::size_t>(world_size()));
        MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    }
    std::vector<int> displs(counts.size(), 0);
    for (std::size_t r = 1; r < counts.size(); ++r) displs[r] = displs[r - 1] + counts[r - 1];
    std::vector<Real> hs(std::size_t(displs.back() + counts.back()));
    MPI_Allgatherv(mine.data(), count, MPI_DOUBLE, hs.data(), counts.data(), displs.data(),
                   MPI_DOUBLE, MPI_COMM_WORLD);
    std::vector<Real> sample;
    sample.reserve(hs.size());
    h_max = 0;
    for (std::size_t r = 0; r < counts.size(); ++r) {
        const auto begin = hs.begin() + displs[r], last = begin + counts[r] - 1;
        sample.insert(sample.end(), begin, last);
        h_max = std::max(h_max, *last);
    }
    auto mid = sample.begin() + std::ptrdiff_t(sample.size() / 2);
    std::nth_element(sample.begin(), mid, sample.end());
    return {*mid, h_max};
}

} // namespace particula::sph::distributed

#include "distributed/solver_exchange.hpp"
#include "distributed/solver_state.hpp"
