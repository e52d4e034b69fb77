#pragma once
// SPH for the compressible Euler equations: the engine, templated on the dimension D, the
// kernel K and the neighbour search S (particula::neighbours::CellList<D> in the library).
//
// Sources: density by summation with h = eta (m/rho)^(1/D) and the grad-h terms Omega
// (Springel & Hernquist, MNRAS 333 (2002) 649; Price, J. Comput. Phys. 231 (2012) 759);
// artificial viscosity in the signal-velocity form (Monaghan, J. Comput. Phys. 136 (1997) 298)
// with the Balsara (1995) limiter, the Morris & Monaghan (1997) switch or the simplified
// Cullen & Dehnen (2010) switch of Price et al., PASA 35 (2018) e031; artificial conductivity
// (Price, J. Comput. Phys. 227 (2008) 10040); leapfrog kick-drift-kick.
//
// Every loop is a gather: particle i sums over its neighbours j and writes only its own
// entries, so results do not depend on the number of threads.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <omp.h>

#include "particula/core/box.hpp"
#include "particula/core/error.hpp"
#include "particula/core/vec.hpp"
#include "particula/methods/sph/settings.hpp"

namespace particula::sph {

/// Cross product magnitude of the velocity curl contribution in D dimensions.
template <int D>
inline Real curl_norm(const std::array<Real, 3> &c) {
    if constexpr (D == 1)
        return 0;
    else if constexpr (D == 2)
        return std::abs(c[2]);
    else
        return std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
}

/// Counters of the work done in the last step, for benchmarks.
struct StepStats {
    std::size_t density_pairs = 0;
    std::size_t force_pairs = 0;
    std::size_t h_iterations = 0;
    std::size_t force_queries = 0; ///< particles whose force loop needed a new cell-list query
    int ghost_passes = 0;
    bool lists_rebuilt = false; ///< the Verlet lists were built in this step
    bool lists_reused = false;  ///< the density loop walked Verlet lists built earlier
    double search_seconds = 0;  ///< cell-list builds (and mirror particles)
    double density_seconds = 0; ///< h-rho solve with div v, curl v
    double force_seconds = 0;   ///< pair loop for forces and energy rates
};

template <int D, class K, class S>
class Solver {
public:
    /// Below this many particles the loops run on one thread (the fork costs more).
    static constexpr std::size_t parallel_threshold = 1024;
    /// The same for the loops with a few operations per particle (kicks, maxima, the EOS).
    static constexpr std::size_t light_threshold = 16384;
    /// The density loop gathers candidates within support * gather_factor * h, so that the
    /// h-rho solve can grow h by this much without a new query (h is predicted, so it rarely
    /// needs to); particles with h above gather_factor times the median go to the coarse grid,
    /// so that every particle at or above the median finds its force neighbours among its
    /// density candidates.
    static constexpr Real gather_factor = 1.05;
    /// m_nb_thread values from here on name a thread's Verlet lists rather than its kept
    /// candidate lists.
    static constexpr std::uint32_t from_verlet = 1u << 16;
    /// Columns of this many cells across for the order of the pair loops (build_walk).
    static constexpr std::size_t walk_tile = 8;

    Solver(InitialData<D> init, const Settings &settings)
        : m_set(settings), m_box(init.box), m_boundary(init.boundary) {
        m_n = init.x.size();
        if (m_n == 0) throw InputError("sph: the initial data holds no particles");
        if (init.v.size() != m_n || init.m.size() != m_n || init.e.size() != m_n ||
            init.h.size() != m_n)
            throw InputError("sph: initial arrays of different lengths");
        for (int a = 0; a < D; ++a)
            if ((m_boundary[std::size_t(a)] == Boundary::periodic) !=
                m_box.periodic[std::size_t(a)])
                throw InputError("sph: box periodicity and boundary kinds disagree");
        m_x = std::move(init.x);
        m_v = std::move(init.v);
        m_m = std::move(init.m);
        m_e = std::move(init.e);
        m_h = std::move(init.h);
        m_id.resize(m_n);
        std::iota(m_id.begin(), m_id.end(), ParticleId(1));
        for (std::size_t i = 0; i < m_n; ++i) {
            if (!m_box.contains(m_x[i]))
                throw InputError(
                    fmt::format("sph: particle {} at {} lies outside the box", i + 1, m_x[i][0]));
            if (!(m_m[i] > 0) || !std::isfinite(m_m[i]))
                throw InputError(
                    fmt::format("sph: particle {} has mass {} (must be > 0)", i + 1, m_m[i]));
            if (m_set.eos == Eos::ideal && (!(m_e[i] >= 0) || !std::isfinite(m_e[i])))
                throw InputError(
                    fmt::format("sph: particle {} has internal energy {} (must be finite and >= 0)",
                                i + 1, m_e[i]));
            if (!(m_h[i] > 0) || !std::isfinite(m_h[i]))
                throw InputError(fmt::format(
                    "sph: particle {} has smoothing length {} (must be > 0)", i + 1, m_h[i]));
            for (int a = 0; a < D; ++a)
                if (!std::isfinite(m_v[i][a]))
                    throw InputError(
                        fmt::format("sph: particle {} has a non-finite velocity", i + 1));
        }
        m_alpha.assign(m_n, m_set.viscosity_switch == ViscositySwitch::none ? m_set.alpha
                                                                            : m_set.alpha_min);
        m_divv_old.assign(m_n, 0);
        m_alpha_u.assign(m_n, m_set.conductivity_switch ? Real(0) : m_set.alpha_u);
        compute_forces();
        if (m_set.viscosity_switch == ViscositySwitch::cullen_dehnen) m_divv_old = m_divv;
        check_finite();
    }

    // --- state -----------------------------------------------------------------------
    std::size_t size() const { return m_n; }
    Real time() const { return m_t; }
    long steps() const { return m_step; }
    const Box<D> &box() const { return m_box; }
    const Settings &settings() const { return m_set; }
    std::span<const Vec<D>> x() const { return {m_x.data(), m_n}; }
    std::span<const Vec<D>> v() const { return {m_v.data(), m_n}; }
    std::span<const Real> m() const { return {m_m.data(), m_n}; }
    std::span<const Real> e() const { return {m_e.data(), m_n}; }
    std::span<const Real> rho() const { return {m_rho.data(), m_n}; }
    std::span<const Real> h() const { return {m_h.data(), m_n}; }
    std::span<const Real> p() const { return {m_p.data(), m_n}; }
    std::span<const Real> omega() const { return {m_omega.data(), m_n}; }
    std::span<const Real> alpha() const { return {m_alpha.data(), m_n}; }
    std::span<const Real> alpha_u() const { return {m_alpha_u.data(), m_n}; }
    std::span<const Vec<D>> acceleration() const { return {m_a.data(), m_n}; }
    std::span<const Real> energy_rate() const { return {m_de.data(), m_n}; }
    std::span<const ParticleId> ids() const { return {m_id.data(), m_n}; }
    Real next_dt() const { return m_dt_next; }
    const StepStats &stats() const { return m_stats; }

    Real total_mass() const {
        Real s = 0;
        for (std::size_t i = 0; i < m_n; ++i) s += m_m[i];
        return s;
    }
    Vec<D> total_momentum() const {
        Vec<D> s{};
        for (std::size_t i = 0; i < m_n; ++i) s += m_m[i] * m_v[i];
        return s;
    }
    Real kinetic_energy() const {
        Real s = 0;
        for (std::size_t i = 0; i < m_n; ++i) s += Real(0.5) * m_m[i] * norm2(m_v[i]);
        return s;
    }
    Real thermal_energy() const {
        Real s = 0;
        for (std::size_t i = 0; i < m_n; ++i) s += m_m[i] * m_e[i];
        return s;
    }

    /// One leapfrog kick-drift-kick step, never past t_stop; returns the step taken.
    Real step(Real t_stop) {
        if (!(t_stop > m_t)) return 0;
        Real dt = std::min(m_dt_next, m_set.dt_max);
        // Land exactly on t_stop; split the last two steps evenly so that no sliver is left.
        if (m_t + dt >= t_stop)
            dt = t_stop - m_t;
        else if (m_t + 2 * dt > t_stop)
            dt = Real(0.5) * (t_stop - m_t);
        const Real half = Real(0.5) * dt;
        m_v_half.resize(m_n);
        m_e_half.resize(m_n);
        const bool evolve_e = m_set.eos == Eos::ideal;
        // Predicted smoothing lengths, dh/dt = h div v / D (from rho h^D = const), so that the
        // h-rho solve usually accepts its first guess.
        const bool predict_h = m_divv.size() == m_n;
        const auto n = static_cast<std::ptrdiff_t>(m_n);
#pragma omp parallel for schedule(static) if (m_n > light_threshold)
        for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
            const auto i = std::size_t(ii);
            m_v_half[i] = m_v[i] + half * m_a[i];
            m_e_half[i] = evolve_e ? m_e[i] + half * m_de[i] : m_e[i];
            m_x[i] += dt * m_v_half[i];
            if (predict_h) m_h[i] *= std::exp(dt * m_divv[i] / Real(D));
            // Predicted velocity and energy at the end of the step for the velocity-dependent
            // (dissipative) forces.
            m_v[i] = m_v_half[i] + half * m_a[i];
            m_e[i] = evolve_e ? std::max(m_e_half[i] + half * m_de[i], Real(0)) : m_e[i];
            apply_boundary(m_x[i], m_v[i], m_v_half[i]);
        }
        m_t = (m_t + dt >= t_stop) ? t_stop : m_t + dt;
        ++m_step;
        if (m_set.sort_every > 0 && m_step % m_set.sort_every == 0) m_sort_pending = true;
        compute_forces();
#pragma omp parallel for schedule(static) if (m_n > light_threshold)
        for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
            const auto i = std::size_t(ii);
            m_v[i] = m_v_half[i] + half * m_a[i];
            if (evolve_e) m_e[i] = m_e_half[i] + half * m_de[i];
        }
        update_switch(dt);
        check_finite();
        return dt;
    }

private:
    /// What the force loop reads of a neighbour, in one place (two cache lines in 3D) rather
    /// than in a dozen arrays; with 1/h, sigma/h^(D+1) and p/(Omega rho^2) precomputed.
    struct alignas(64) PairData {
        Vec<D> x, v;
        Real inv_h, m, rho, pterm, c, visc, p, e, alpha_u;
    };
    /// The density loop's candidates of one particle, one array per quantity (per thread).
    struct alignas(64) Candidates {
        std::vector<std::uint32_t> j;
        std::array<std::vector<Real>, D> dx, dv;
        std::vector<Real> r, inv_r, m;
        std::size_t n = 0;
        void clear() { n = 0; }
        std::size_t size() const { return n; }
        void grow(std::size_t capacity) {
            if (capacity <= j.size()) return;
            capacity = std::max(capacity, 2 * j.size());
            j.resize(capacity);
            for (auto &col : dx) col.resize(capacity);
            for (auto &col : dv) col.resize(capacity);
            r.resize(capacity);
            inv_r.resize(capacity);
            m.resize(capacity);
        }
        void push(std::uint32_t index, const Vec<D> &sep, Real r2, Real mass, const Vec<D> &dvel) {
            if (n == j.size()) grow(n + 64);
            j[n] = index;
            for (int a = 0; a < D; ++a) {
                dx[std::size_t(a)][n] = sep[a];
                dv[std::size_t(a)][n] = dvel[a];
            }
            r[n] = r2;
            m[n] = mass;
            ++n;
        }
        void push_pair(std::uint32_t index, const Vec<D> &sep, Real r2) {
            if (n == j.size()) grow(n + 64);
            j[n] = index;
            for (int a = 0; a < D; ++a) dx[std::size_t(a)][n] = sep[a];
            r[n] = r2;
            ++n;
        }
        /// r^2 -> r, and 1/r (0 for the particle itself).
        void finish() {
            Real *pr = r.data(), *pinv = inv_r.data();
#pragma omp simd
            for (std::size_t k = 0; k < n; ++k) {
                const Real rk = std::sqrt(pr[k]);
                pr[k] = rk;
                pinv[k] = rk > 0 ? 1 / rk : Real(0);
            }
        }
    };
    // --- boundaries -------------------------------------------------------------------
    void apply_boundary(Vec<D> &x, Vec<D> &v, Vec<D> &vh) const {
        for (int a = 0; a < D; ++a) {
            const auto k = std::size_t(a);
            if (m_boundary[k] == Boundary::periodic) continue;
            if (m_boundary[k] == Boundary::wall) {
                // A particle that crossed a wall is reflected back with its normal velocity
                // reversed (only happens with steps too large for the wall pressure to act).
                if (x[a] < m_box.lo[a]) {
                    x[a] = 2 * m_box.lo[a] - x[a];
                    v[a] = -v[a];
                    vh[a] = -vh[a];
                } else if (x[a] >= m_box.hi[a]) {
                    x[a] = 2 * m_box.hi[a] - x[a];
                    v[a] = -v[a];
                    vh[a] = -vh[a];
                }
            }
        }
        x = m_box.wrap(x);
    }

    /// Mirror particles across the reflecting walls: every particle (real or earlier mirror)
    /// within `reach` of a wall gets an image with the normal velocity reversed.
    void make_ghosts(Real reach) {
        m_x.resize(m_n);
        m_v.resize(m_n);
        m_m.resize(m_n);
        m_source.resize(m_n);
        std::iota(m_source.begin(), m_source.end(), std::size_t(0));
        for (int a = 0; a < D; ++a) {
            if (m_boundary[std::size_t(a)] != Boundary::wall) continue;
            const std::size_t count = m_x.size();
            for (std::size_t i = 0; i < count; ++i) {
                for (int side = 0; side < 2; ++side) {
                    const Real wall = side == 0 ? m_box.lo[a] : m_box.hi[a];
                    if (std::abs(m_x[i][a] - wall) >= reach) continue;
                    Vec<D> xg = m_x[i];
                    Vec<D> vg = m_v[i];
                    xg[a] = 2 * wall - xg[a];
                    vg[a] = -vg[a];
                    m_x.push_back(xg);
                    m_v.push_back(vg);
                    m_m.push_back(m_m[i]);
                    m_source.push_back(m_source[i]);
                }
            }
        }
    }

    void copy_to_ghosts() {
        const std::size_t total = m_x.size();
        for (std::size_t g = m_n; g < total; ++g) {
            const std::size_t s = m_source[g];
            m_rho[g] = m_rho[s];
            m_h[g] = m_h[s];
            m_omega[g] = m_omega[s];
            m_p[g] = m_p[s];
            m_c[g] = m_c[s];
            m_e[g] = m_e[s];
            m_visc[g] = m_visc[s];
        }
    }

    void drop_ghosts() {
        for (auto *col : {&m_rho, &m_h, &m_omega, &m_p, &m_c, &m_e, &m_visc}) col->resize(m_n);
        m_x.resize(m_n);
        m_v.resize(m_n);
        m_m.resize(m_n);
    }

    static Real pow_d(Real x) {
        Real y = x;
        for (int a = 1; a < D; ++a) y *= x;
        return y;
    }

    // --- equation of state ------------------------------------------------------------
    Real pressure(Real rho, Real e) const {
        if (m_set.eos == Eos::ideal) return (m_set.gamma - 1) * rho * e;
        return m_set.sound_speed * m_set.sound_speed * rho;
    }
    Real sound_speed(Real rho, Real p) const {
        if (m_set.eos == Eos::ideal) return std::sqrt(m_set.gamma * std::max(p, Real(0)) / rho);
        return m_set.sound_speed;
    }

    // --- locality ---------------------------------------------------------------------
    void sort_by_cell() {
        const auto &order = m_search.sorted_order();
        std::vector<std::size_t> perm;
        perm.reserve(m_n);
        for (std::size_t k : order)
            if (k < m_n) perm.push_back(k);
        if (perm.size() != m_n) return;
        auto apply = [&](auto &col) {
            using T = typename std::decay_t<decltype(col)>::value_type;
            std::vector<T> out(m_n);
            const auto n = static_cast<std::ptrdiff_t>(m_n);
#pragma omp parallel for schedule(static) if (m_n > light_threshold)
            for (std::ptrdiff_t i = 0; i < n; ++i) out[std::size_t(i)] = col[perm[std::size_t(i)]];
            col.swap(out);
        };
        m_verlet_valid = false; // the lists hold the old indices
        apply(m_x);
        apply(m_v);
        apply(m_m);
        apply(m_e);
        apply(m_h);
        apply(m_id);
        apply(m_alpha);
        apply(m_alpha_u);
        apply(m_divv_old);
        if (m_v_half.size() == m_n) apply(m_v_half);
        if (m_e_half.size() == m_n) apply(m_e_half);
    }

    /// Box lengths and half lengths (infinite where not periodic) for the minimum image as
    /// branch-free selects in the pair loops: the same arithmetic as Box::separation, so the
    /// same separation bit for bit.
    std::pair<std::array<Real, D>, std::array<Real, D>> minimum_image() const {
        std::array<Real, D> period{}, half_period{};
        for (int a = 0; a < D; ++a) {
            const auto k = std::size_t(a);
            period[k] = m_box.length(a);
            half_period[k] =
                m_box.periodic[k] ? Real(0.5) * period[k] : std::numeric_limits<Real>::infinity();
        }
        return {period, half_period};
    }

    /// Writes the candidates list[0, count) into c (index, x_i - x_j, r^2) and keeps those
    /// for which accept(j, r^2) holds, without a branch on the distance (a coin flip near the
    /// edge of the support): every candidate is written, the count advances by the test.
    template <class Position, class Accept>
    static void filter_candidates(const std::uint32_t *list, std::size_t count, const Vec<D> &xi,
                                  const std::array<Real, D> &period,
                                  const std::array<Real, D> &half_period, Position position,
                                  Accept accept, Candidates &c) {
        c.grow(count);
        std::uint32_t *cj = c.j.data();
        Real *cr = c.r.data();
        std::size_t kept = 0;
        for (std::size_t k = 0; k < count; ++k) {
            const std::uint32_t j = list[k];
            const Vec<D> &xj = position(j);
            Real r2 = 0;
            for (int a = 0; a < D; ++a) {
                const auto ax = std::size_t(a);
                Real d = xi[a] - xj[a];
                d = d > half_period[ax] ? d - period[ax] : d;
                d = d < -half_period[ax] ? d + period[ax] : d;
                c.dx[ax][kept] = d;
                r2 += d * d;
            }
            cj[kept] = j;
            cr[kept] = r2;
            kept += accept(j, r2) ? 1u : 0u;
        }
        c.n = kept;
    }

    /// Where the force loop finds particle i's candidates: its Verlet list or the copy of its
    /// density-loop candidates.
    const std::uint32_t *candidate_list(std::size_t i) const {
        const std::uint32_t src = m_nb_thread[i];
        return (src >= from_verlet ? m_vl[src - from_verlet].data() : m_nb[src].data()) +
               m_nb_begin[i];
    }

    /// The order in which the pair loops visit the real particles: cell by cell, the cells in
    /// columns of walk_tile x walk_tile cells across axes 0 and 1, each column swept along
    /// axis 2.  A row-major sweep touches three planes of cells at a time (about 20 MB of
    /// neighbour data at 128^3, more than a core's share of the L3 cache); a column touches
    /// (walk_tile + 2)^2 x 3 cells.  The storage stays row-major, so the cell list's runs of
    /// cells along axis 0 stay contiguous; each particle's sums do not depend on the order.
    void build_walk() {
        std::array<std::size_t, 3> nc{1, 1, 1};
        const auto per_axis = m_search.cells_per_axis();
        for (int a = 0; a < D; ++a) nc[std::size_t(a)] = per_axis[std::size_t(a)];
        m_walk.clear();
        m_walk.reserve(m_n);
        for (std::size_t ty = 0; ty < nc[1]; ty += walk_tile)
            for (std::size_t tx = 0; tx < nc[0]; tx += walk_tile)
                for (std::size_t iz = 0; iz < nc[2]; ++iz)
                    for (std::size_t iy = ty; iy < std::min(ty + walk_tile, nc[1]); ++iy)
                        for (std::size_t ix = tx; ix < std::min(tx + walk_tile, nc[0]); ++ix)
                            for (std::size_t j :
                                 m_search.cell_particles((iz * nc[1] + iy) * nc[0] + ix))
                                if (j < m_n) m_walk.push_back(std::uint32_t(j));
        PARTICULA_ASSERT(m_walk.size() == m_n);
    }

    /// Particles per piece of work in the pair loops: large pieces, so that each thread sweeps
    /// a region of its own (with pieces of 64 the threads took turns in one region, and each
    /// core's cache fetched all of it: 64^3 with 2 threads about 4% slower than with 1024), but
    /// at least 16 per thread for the balance.
    int pair_chunk() const {
        const auto threads = std::size_t(std::max(1, omp_get_max_threads()));
        return int(std::clamp<std::size_t>(m_n / (16 * threads), 64, 1024));
    }

    /// The median smoothing length of the real particles, from at most 4096 evenly spaced
    /// ones (it only sizes the cells and picks the large-h particles, so a sample will do).
    Real median_h() const {
        const std::size_t stride = std::max<std::size_t>(1, m_n / 4096);
        std::vector<Real> hs;
        hs.reserve(m_n / stride + 1);
        for (std::size_t i = 0; i < m_n; i += stride) hs.push_back(m_h[i]);
        auto mid = hs.begin() + std::ptrdiff_t(hs.size() / 2);
        std::nth_element(hs.begin(), mid, hs.end());
        return *mid;
    }

    /// The largest h of the first `count` particles.
    Real max_h(std::size_t count) const {
        Real hmax = 0;
        const auto n = static_cast<std::ptrdiff_t>(count);
#pragma omp parallel for schedule(static) reduction(max : hmax) if (count > light_threshold)
        for (std::ptrdiff_t i = 0; i < n; ++i) hmax = std::max(hmax, m_h[std::size_t(i)]);
        return hmax;
    }

    // --- density and smoothing length -------------------------------------------------
    /// Solve rho_i(h_i) = m_i (eta/h_i)^D for every real particle (Newton, bisection when
    /// Newton leaves the bracket); then Omega, div v and |curl v|.
    void compute_density(Real search_h, Real h_cell) {
        const Real support = K::support;
        const std::size_t total = m_x.size();
        m_rho.resize(total);
        m_omega.resize(total);
        m_divv.resize(m_n);
        m_curlv.resize(m_n);
        m_h.resize(total);
        std::size_t pairs = 0, iterations = 0;
        const Real radius_cap = support * search_h;
        const auto n = static_cast<std::ptrdiff_t>(m_n);
        bool failed = false;
        std::size_t failed_at = 0;
        // The final candidate list of each particle is kept (index only) for the force loop.
        m_nb.resize(std::size_t(std::max(1, omp_get_max_threads())));
        m_scratch.resize(m_nb.size());
        m_nb_thread.resize(m_n);
        m_nb_begin.resize(m_n);
        m_nb_count.resize(m_n);
        m_nb_radius.resize(m_n);
        // Verlet lists: candidates within the gather radius plus a skin at the positions
        // m_x_ref, valid while the particles have moved less than the skin allows.  They are
        // rebuilt when half the skin is used up and after a reordering; not used with mirror
        // particles (their set changes every step).
        const bool no_ghosts = m_x.size() == m_n && m_set.verlet_skin > 0;
        Real max_disp = 0;
        if (no_ghosts && m_verlet_valid) {
            const auto count = static_cast<std::ptrdiff_t>(m_n);
#pragma omp parallel for schedule(static) reduction(max : max_disp) if (m_n > light_threshold)
            for (std::ptrdiff_t i = 0; i < count; ++i) {
                const auto k = std::size_t(i);
                max_disp = std::max(max_disp, norm2(m_box.separation(m_x[k], m_x_ref[k])));
            }
            max_disp = std::sqrt(max_disp);
        }
        const bool rebuild = no_ghosts && (!m_verlet_valid || 4 * max_disp > m_skin);
        const bool use_verlet = no_ghosts && m_verlet_valid && !rebuild;
        if (rebuild) {
            max_disp = 0;
            m_skin = m_set.verlet_skin * support * h_cell;
            m_vl.resize(std::max(m_vl.size(), m_nb.size()));
            m_vl_thread.resize(m_n);
            m_vl_begin.resize(m_n);
            m_vl_count.resize(m_n);
            m_vl_radius.assign(m_n, 0);
        }
        const Real skin = m_skin;
        m_stats.lists_rebuilt = m_stats.lists_rebuilt || rebuild;
        m_stats.lists_reused = m_stats.lists_reused || use_verlet;
        const auto [period, half_period] = minimum_image();
        build_walk();
        const std::uint32_t *walk = m_walk.data();
        const int chunk = pair_chunk();
#pragma omp parallel reduction(+ : pairs, iterations) if (m_n > parallel_threshold)
        {
            const auto thread = std::size_t(omp_get_thread_num());
            auto &kept = m_nb[thread];
            kept.clear();
            if (rebuild) m_vl[thread].clear();
            // The candidates of one particle, one array per quantity, so that the sweeps over
            // them vectorise: index, separation x_i - x_j, r^2 then r, 1/r, m_j, v_j - v_i.
            auto &c = m_scratch[thread];
#pragma omp for schedule(dynamic, chunk)
            for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
                const auto i = std::size_t(walk[ii]);
                Real h = m_h[i];
                const Real mi = m_m[i];
                const Vec<D> xi = m_x[i], vi = m_v[i];
                Real h_lo = 0, h_hi = std::numeric_limits<Real>::infinity();
                Real gather_h = 0;
                Real gather_radius = 0;
                bool converged = false;
                Real rho_s = 0, dwdh_sum = 0, divv = 0;
                std::array<Real, 3> curl{0, 0, 0};
                std::size_t count = 0, pairs_here = 0;
                bool from_list = false; // the candidates came from i's Verlet list
                for (int it = 0; it < m_set.h_max_iterations; ++it) {
                    if (support * h > support * gather_h) {
                        // Gather the candidates once for a range of h.
                        gather_h = std::min(gather_factor * h, search_h);
                        if (h > gather_h) h = gather_h;
                        c.clear();
                        gather_radius = std::min(support * gather_h, radius_cap);
                        const Real r2_gather = gather_radius * gather_radius;
                        auto take = [&](std::size_t j, const Vec<D> &dx, Real r2) {
                            c.push(std::uint32_t(j), dx, r2, m_m[j], m_v[j] - vi);
                        };
                        if (use_verlet &&
                            (gather_radius + 2 * max_disp) * (1 + Real(1e-12)) <= m_vl_radius[i]) {
                            // Every particle now within the gather radius is in the list;
                            // then the masses and velocities of those inside.
                            from_list = true;
                            filter_candidates(
                                m_vl[m_vl_thread[i]].data() + m_vl_begin[i], m_vl_count[i], xi,
                                period, half_period,
                                [&](std::uint32_t j) -> const Vec<D> & { return m_x[j]; },
                                [&](std::uint32_t, Real r2) { return r2 < r2_gather; }, c);
                            const std::size_t inside = c.n;
                            const std::uint32_t *cj = c.j.data();
                            Real *cm = c.m.data();
                            for (std::size_t k = 0; k < inside; ++k) {
                                const std::size_t j = cj[k];
                                cm[k] = m_m[j];
                                for (int a = 0; a < D; ++a)
                                    c.dv[std::size_t(a)][k] = m_v[j][a] - vi[a];
                            }
                        } else if (rebuild) {
                            from_list = true;
                            auto &vl = m_vl[thread];
                            m_vl_thread[i] = std::uint32_t(thread);
                            m_vl_begin[i] = vl.size();
                            m_vl_radius[i] = gather_radius + skin;
                            m_search.for_each_neighbour(
                                xi, gather_radius + skin,
                                [&](std::size_t j, const Vec<D> &dx, Real r2) {
                                    vl.push_back(std::uint32_t(j));
                                    if (r2 < r2_gather) take(j, dx, r2);
                                });
                            m_vl_count[i] = std::uint32_t(vl.size() - m_vl_begin[i]);
                        } else {
                            from_list = false;
                            m_search.for_each_neighbour(xi, gather_radius, take);
                        }
                        c.finish();
                    }
                    ++iterations;
                    // One sweep gives W and dW/dh, which share f(q) (sigma f / h^D and
                    // -sigma (D f + q f') / h^(D+1)), and div v and curl v at this h: when this
                    // h is accepted, no second sweep is needed.
                    const Real inv_h = 1 / h;
                    const Real q_max = support;
                    Real sf = 0, sdf = 0, sdv = 0, sc0 = 0, sc1 = 0, sc2 = 0;
                    std::size_t inside = 0;
                    count = c.size();
                    const Real *cr = c.r.data(), *cinv = c.inv_r.data(), *cm = c.m.data();
                    const Real *dx0 = c.dx[0].data(), *dv0 = c.dv[0].data();
                    const Real *dx1 = D > 1 ? c.dx[1].data() : dx0,
                               *dv1 = D > 1 ? c.dv[1].data() : dv0;
                    const Real *dx2 = D > 2 ? c.dx[2].data() : dx0,
                               *dv2 = D > 2 ? c.dv[2].data() : dv0;
#pragma omp simd reduction(+ : sf, sdf, sdv, sc0, sc1, sc2, inside)
                    for (std::size_t k = 0; k < count; ++k) {
                        const Real mj = cm[k];
                        const Real q = cr[k] * inv_h;
                        const Real f = K::f(q);
                        const Real df = K::df(q);
                        sf += mj * f;
                        sdf += mj * (Real(D) * f + q * df);
                        inside += q < q_max ? 1u : 0u;
                        // v_j - v_i against x_i - x_j, times m_j W'(r)/r (without sigma/h^(D+1)).
                        const Real g = df * mj * cinv[k];
                        if constexpr (D == 1) {
                            sdv += g * dv0[k] * dx0[k];
                        } else if constexpr (D == 2) {
                            sdv += g * (dv0[k] * dx0[k] + dv1[k] * dx1[k]);
                            sc2 += g * (dv0[k] * dx1[k] - dv1[k] * dx0[k]);
                        } else {
                            sdv += g * (dv0[k] * dx0[k] + dv1[k] * dx1[k] + dv2[k] * dx2[k]);
                            sc0 += g * (dv1[k] * dx2[k] - dv2[k] * dx1[k]);
                            sc1 += g * (dv2[k] * dx0[k] - dv0[k] * dx2[k]);
                            sc2 += g * (dv0[k] * dx1[k] - dv1[k] * dx0[k]);
                        }
                    }
                    const Real inv_hd = pow_d(inv_h);
                    rho_s = K::sigma() * sf * inv_hd;
                    dwdh_sum = -K::sigma() * sdf * inv_hd * inv_h;
                    const Real gnorm = K::sigma() * inv_hd * inv_h;
                    divv = sdv * gnorm;
                    curl = {sc0 * gnorm, sc1 * gnorm, sc2 * gnorm};
                    pairs_here = inside;
                    const Real rho_h = mi * pow_d(m_set.eta / h);
                    const Real f = rho_s - rho_h;
                    const Real fp = dwdh_sum + Real(D) * rho_h / h;
                    if (f < 0)
                        h_lo = std::max(h_lo, h);
                    else
                        h_hi = std::min(h_hi, h);
                    Real h_new = fp > 0 ? h - f / fp : -1;
                    if (!(h_new > h_lo && h_new < h_hi)) {
                        h_new = std::isfinite(h_hi) ? Real(0.5) * (h_lo + h_hi) : Real(1.5) * h;
                    }
                    if (h_new > search_h) h_new = search_h;
                    const Real change = std::abs(h_new - h) / h;
                    if (change < m_set.h_tolerance) {
                        converged = true;
                        break;
                    }
                    if (h_new >= search_h && h >= search_h) break; // hit the search cap
                    h = h_new;
                }
                pairs += pairs_here;
                if (!converged && h < search_h) {
#pragma omp critical(sph_h_failed)
                    {
                        failed = true;
                        failed_at = i;
                    }
                }
                m_h[i] = h;
                m_rho[i] = rho_s;
                if (from_list) {
                    // The force loop walks the Verlet list itself (every particle now within
                    // its radius less twice the largest displacement is in it), rather than a
                    // copy of the candidates: at 128^3 those copies were about 0.5 GB a step.
                    m_nb_thread[i] = from_verlet + m_vl_thread[i];
                    m_nb_begin[i] = m_vl_begin[i];
                    m_nb_count[i] = m_vl_count[i];
                    m_nb_radius[i] = (m_vl_radius[i] - 2 * max_disp) * (1 - Real(1e-12));
                } else {
                    m_nb_thread[i] = std::uint32_t(thread);
                    m_nb_begin[i] = kept.size();
                    m_nb_count[i] = std::uint32_t(count);
                    m_nb_radius[i] = gather_radius;
                    kept.insert(kept.end(), c.j.begin(), c.j.begin() + std::ptrdiff_t(count));
                }
                // Omega = 1 - (dh/drho) sum m_j dW/dh with dh/drho = -h/(D rho).
                m_omega[i] =
                    m_set.scheme == Scheme::gradh ? 1 + h / (Real(D) * rho_s) * dwdh_sum : Real(1);
                const Real norm_factor = 1 / (m_omega[i] * rho_s);
                m_divv[i] = divv * norm_factor;
                m_curlv[i] = curl_norm<D>(curl) * norm_factor;
            }
        }
        if (rebuild) {
            m_x_ref.assign(m_x.begin(), m_x.begin() + std::ptrdiff_t(m_n));
            m_verlet_valid = true;
        }
        m_stats.density_pairs = pairs;
        m_stats.h_iterations = iterations;
        if (failed)
            throw RunError(fmt::format(
                "sph: the smoothing length of particle {} did not converge in {} iterations at "
                "step {}, t = {} (raise sph.h_max_iterations or check the initial data)",
                m_id[failed_at], m_set.h_max_iterations, m_step, m_t));
    }

    // --- forces ---------------------------------------------------------------------
    struct PairTotals {
        Vec<D> acc{};
        Real de = 0;
        Real vsig_max = 0;
        Real lapu = 0; ///< lap u for the conductivity switch (Brookshaw 1985)
    };

    /// The pair terms of particle i over its kept neighbours c (index, x_i - x_j, r, 1/r):
    /// pressure force and p dV work, Monaghan viscosity with its heating, Price (2008)
    /// conductivity, and the largest signal velocity.  One pass without branches over arrays,
    /// so that it vectorises.
    template <bool GradH>
    PairTotals pair_sums(const PairData &di, const Candidates &c, Real beta) const {
        const PairData *pd = m_pair.data();
        const std::uint32_t *cj = c.j.data();
        const Real *cr = c.r.data(), *cinv = c.inv_r.data();
        const Real *dx0 = c.dx[0].data();
        const Real *dx1 = D > 1 ? c.dx[1].data() : dx0;
        const Real *dx2 = D > 2 ? c.dx[2].data() : dx0;
        const std::size_t count = c.size();
        const Real inv_hi = di.inv_h, rhoi = di.rho, ci = di.c;
        const Real gnorm_i = K::sigma() * pow_d(inv_hi) * inv_hi;
        const Real pi_term = di.pterm, vci = di.visc, pi = di.p, ei = di.e, aui = di.alpha_u;
        Real a0 = 0, a1 = 0, a2 = 0, de_press = 0, de_diss = 0, lapu = 0;
        Real vsig_max = 2 * ci;
#pragma omp simd reduction(+ : a0, a1, a2, de_press, de_diss, lapu) reduction(max : vsig_max)
        for (std::size_t k = 0; k < count; ++k) {
            const PairData &pj = pd[cj[k]];
            const Real r = cr[k], inv_r = cinv[k];
            const Real gi = K::df(r * inv_hi) * gnorm_i * inv_r;
            const Real inv_hj = pj.inv_h;
            const Real gj = K::df(r * inv_hj) * (K::sigma() * pow_d(inv_hj) * inv_hj) * inv_r;
            const Real mj = pj.m;
            const Real dv0 = di.v[0] - pj.v[0];
            Real dv1 = 0, dv2 = 0;
            if constexpr (D > 1) dv1 = di.v[1] - pj.v[1];
            if constexpr (D > 2) dv2 = di.v[2] - pj.v[2];
            Real vdx = dv0 * dx0[k];
            if constexpr (D > 1) vdx += dv1 * dx1[k];
            if constexpr (D > 2) vdx += dv2 * dx2[k];
            const Real gbar = Real(0.5) * (gi + gj);
            Real fp;
            if constexpr (GradH) {
                fp = mj * (pi_term * gi + pj.pterm * gj);
                de_press += mj * pi_term * gi * vdx;
            } else {
                fp = mj * (pi_term + pj.pterm) * gbar;
                de_press += mj * pj.pterm * gbar * vdx;
            }
            const Real inv_rhobar = 2 / (rhoi + pj.rho);
            // For receding pairs mu = 0 and the viscous terms vanish: no branch.
            const Real mu = std::min(vdx * inv_r, Real(0));
            const Real vsig = ci + pj.c - beta * mu;
            vsig_max = std::max(vsig_max, vsig);
            const Real alpha_ij = Real(0.5) * (vci + pj.visc);
            const Real fv = -Real(0.5) * alpha_ij * vsig * mu * inv_rhobar * mj * gbar;
            de_diss += Real(0.5) * fv * vdx;
            const Real vsig_u = std::sqrt(std::abs(pi - pj.p) * inv_rhobar);
            const Real au_ij = Real(0.5) * (aui + pj.alpha_u);
            de_diss += au_ij * mj * vsig_u * (ei - pj.e) * inv_rhobar * gbar * r;
            lapu += mj * (ei - pj.e) * inv_rhobar * gi;
            const Real f = fp + fv;
            a0 -= f * dx0[k];
            if constexpr (D > 1) a1 -= f * dx1[k];
            if constexpr (D > 2) a2 -= f * dx2[k];
        }
        PairTotals t;
        t.acc[0] = a0;
        if constexpr (D > 1) t.acc[1] = a1;
        if constexpr (D > 2) t.acc[2] = a2;
        t.de = de_press + de_diss;
        t.vsig_max = vsig_max;
        t.lapu = 2 * lapu;
        return t;
    }

    void compute_forces() {
        const Real support = K::support;
        m_stats.ghost_passes = 0;
        m_stats.search_seconds = m_stats.density_seconds = m_stats.force_seconds = 0;
        m_stats.lists_rebuilt = m_stats.lists_reused = false;
        bool has_walls = false;
        for (auto b : m_boundary) has_walls = has_walls || b == Boundary::wall;
        m_e.resize(m_n);
        m_h.resize(m_n);
        Real hmax = max_h(m_n);
        // Cells sized for the bulk of the particles; the few with a much larger h (the hot
        // bubble of a blast) query more cells, and are found by the others through a second
        // grid, so that they do not inflate every particle's search.
        const Real h_cell = median_h();
        // The h solve may grow h by this much before the neighbour structures are rebuilt.
        Real growth = Real(1.5);
        for (int pass = 0;; ++pass) {
            const Real search_h = growth * hmax;
            if (has_walls)
                make_ghosts(support * search_h);
            else
                m_source.clear();
            const std::size_t total = m_x.size();
            m_h.resize(total);
            for (std::size_t g = m_n; g < total; ++g) m_h[g] = m_h[m_source[g]];
            const double t_search = omp_get_wtime();
            m_search.build(std::span<const Vec<D>>(m_x.data(), total), m_box,
                           support * Real(1.1) * h_cell);
            m_stats.search_seconds += omp_get_wtime() - t_search;
            if (m_sort_pending && pass == 0) {
                m_sort_pending = false;
                drop_ghosts();
                sort_by_cell();
                --pass;
                continue;
            }
            const double t_density = omp_get_wtime();
            compute_density(search_h, h_cell);
            m_stats.density_seconds += omp_get_wtime() - t_density;
            ++m_stats.ghost_passes;
            const Real new_max = max_h(m_n);
            if (new_max < search_h * Real(0.999)) break;
            if (pass > 20) throw RunError("sph: the smoothing lengths grow without bound");
            hmax = new_max;
            growth *= 2;
            drop_ghosts();
            m_h.resize(m_n);
        }
        const std::size_t total = m_x.size();
        m_p.resize(total);
        m_c.resize(total);
        m_e.resize(total);
        m_visc.resize(total);
        m_balsara.resize(m_n);
        const auto n_real = static_cast<std::ptrdiff_t>(m_n);
#pragma omp parallel for schedule(static) if (m_n > light_threshold)
        for (std::ptrdiff_t ii = 0; ii < n_real; ++ii) {
            const auto i = std::size_t(ii);
            m_p[i] = pressure(m_rho[i], m_e[i]);
            m_c[i] = sound_speed(m_rho[i], m_p[i]);
            Real b = 1;
            if (m_set.balsara && D > 1) {
                const Real dv = std::abs(m_divv[i]);
                b = dv / (dv + m_curlv[i] + Real(1e-4) * m_c[i] / m_h[i]);
            }
            m_balsara[i] = b;
            m_visc[i] = m_alpha[i] * b;
        }
        copy_to_ghosts();
        const bool gradh = m_set.scheme == Scheme::gradh;
        // Per-particle factors of the pair terms, so that the pair loop divides only by r and
        // by the mean density: 1/h, sigma/h^(D+1) (grad W = df(r/h) sigma/h^(D+1) dx/r) and
        // the pressure term p/(Omega rho^2).
        m_pair.resize(total);
        const bool ideal = m_set.eos == Eos::ideal;
        const auto n_total = static_cast<std::ptrdiff_t>(total);
#pragma omp parallel for schedule(static) if (m_n > light_threshold)
        for (std::ptrdiff_t ii = 0; ii < n_total; ++ii) {
            const auto i = std::size_t(ii);
            const Real inv_h = 1 / m_h[i];
            PairData &d = m_pair[i];
            d.x = m_x[i];
            d.v = m_v[i];
            d.inv_h = inv_h;
            d.m = m_m[i];
            d.rho = m_rho[i];
            d.pterm = gradh ? m_p[i] / (m_omega[i] * m_rho[i] * m_rho[i])
                            : m_p[i] / (m_rho[i] * m_rho[i]);
            d.c = m_c[i];
            d.visc = m_visc[i];
            d.p = m_p[i];
            d.e = m_e[i];
            // No conductivity for the isothermal EOS (e is the placeholder c^2 there).
            d.alpha_u = ideal ? m_alpha_u[i < m_n ? i : m_source[i]] : Real(0);
        }

        // Pair loop: accelerations, energy rates, signal velocities.
        m_a.resize(m_n);
        m_de.resize(m_n);
        m_vsig.resize(m_n);
        const Real hmax_all = max_h(total);
        // Particles with h above h_big are also put in a coarse grid of their own.
        const Real h_big = std::min(hmax_all, gather_factor * median_h());
        m_big_index.clear();
        m_x_big.clear();
        for (std::size_t j = 0; j < total; ++j)
            if (m_h[j] > h_big) {
                m_big_index.push_back(j);
                m_x_big.push_back(m_x[j]);
            }
        const bool has_big = !m_big_index.empty();
        if (has_big)
            m_search_big.build(std::span<const Vec<D>>(m_x_big.data(), m_x_big.size()), m_box,
                               support * hmax_all);
        const Real big_radius = support * hmax_all;
        const Real beta = m_set.beta;
        m_lapu.resize(m_n);
        std::size_t pairs = 0;
        const double t_force = omp_get_wtime();
        const auto n = static_cast<std::ptrdiff_t>(m_n);
        Real dt_min = std::numeric_limits<Real>::infinity();
        std::size_t queries = 0;
        const Real support2 = support * support;
        const PairData *pd = m_pair.data();
        const auto [period, half_period] = minimum_image();
        const std::uint32_t *walk = m_walk.data();
        const int chunk = pair_chunk();
#pragma omp parallel reduction(+ : pairs, queries) reduction(min : dt_min) if (m_n > parallel_threshold)
        {
            auto &c = m_scratch[std::size_t(omp_get_thread_num())];
#pragma omp for schedule(dynamic, chunk)
            for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
                const auto i = std::size_t(walk[ii]);
                const PairData &di = pd[i];
                const Real hi = m_h[i];
                // Every j with r < support max(h_i, h_j), once: from the main grid those within
                // support max(h_i, h_big), from the coarse grid the large-h ones beyond that.
                const Real radius = support * std::max(hi, h_big);
                const Real r2_max = radius * radius;
                const Real r2_own = support2 * hi * hi;
                c.clear();
                auto keep = [&](std::size_t j, const Vec<D> &dx, Real r2) {
                    if (j == i) return;
                    // r < support max(h_i, h_j), with h_j as 1/h_j.
                    const Real inv_hj = pd[j].inv_h;
                    if (r2 >= r2_own && r2 * inv_hj * inv_hj >= support2) return;
                    c.push_pair(std::uint32_t(j), dx, r2);
                };
                if (radius <= m_nb_radius[i]) {
                    // The density loop's candidates cover the radius: the same particles in the
                    // same order as a new query.
                    filter_candidates(
                        candidate_list(i), m_nb_count[i], di.x, period, half_period,
                        [&](std::uint32_t j) -> const Vec<D> & { return pd[j].x; },
                        [&](std::uint32_t j, Real r2) {
                            const Real inv_hj = pd[j].inv_h;
                            return (r2 < r2_max) &
                                   ((r2 < r2_own) | (r2 * inv_hj * inv_hj < support2)) & (j != i);
                        },
                        c);
                } else {
                    ++queries;
                    m_search.for_each_neighbour(di.x, radius,
                                                [&](std::size_t j, const Vec<D> &dx, Real r2) {
                                                    if (r2 < r2_max) keep(j, dx, r2);
                                                });
                }
                if (has_big)
                    m_search_big.for_each_neighbour(di.x, big_radius,
                                                    [&](std::size_t k, const Vec<D> &dx, Real r2) {
                                                        if (r2 < r2_max) return; // found above
                                                        keep(m_big_index[k], dx, r2);
                                                    });
                c.finish();
                pairs += c.size();
                const PairTotals t =
                    gradh ? pair_sums<true>(di, c, beta) : pair_sums<false>(di, c, beta);
                m_a[i] = t.acc;
                m_de[i] = t.de;
                m_vsig[i] = t.vsig_max;
                m_lapu[i] = t.lapu;
                Real dti = m_set.cfl * hi / t.vsig_max;
                const Real amag = norm(t.acc);
                if (amag > 0) dti = std::min(dti, m_set.force_factor * std::sqrt(hi / amag));
                dt_min = std::min(dt_min, dti);
            }
        }
        m_stats.force_pairs = pairs;
        m_stats.force_queries = queries;
        m_stats.force_seconds = omp_get_wtime() - t_force;
        m_dt_next = dt_min;
        drop_ghosts();
        m_h.resize(m_n);
    }

    /// Time-dependent viscosity and conductivity switches, applied after the step with the new
    /// div v and lap u.
    void update_switch(Real dt) {
        if (m_set.conductivity_switch && m_set.eos == Eos::ideal && dt > 0) {
            // Implicit in the decay, so alpha_u stays in [0, alpha_u max].
            const auto n = static_cast<std::ptrdiff_t>(m_n);
#pragma omp parallel for schedule(static) if (m_n > light_threshold)
            for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
                const auto i = std::size_t(ii);
                const Real H = K::support * m_h[i];
                const Real src = m_set.conductivity_beta * H * std::abs(m_lapu[i]) /
                                 std::sqrt(std::max(m_e[i], Real(1e-300)));
                const Real a = (m_alpha_u[i] + dt * src) / (1 + dt * m_vsig[i] / H);
                m_alpha_u[i] = std::min(a, m_set.alpha_u);
            }
        }
        if (m_set.viscosity_switch == ViscositySwitch::none || !(dt > 0)) return;
        const Real amax = m_set.alpha, amin = m_set.alpha_min;
        const auto n = static_cast<std::ptrdiff_t>(m_n);
#pragma omp parallel for schedule(static) if (m_n > light_threshold)
        for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
            const auto i = std::size_t(ii);
            const Real tau = m_h[i] / (m_set.decay_length * std::max(m_c[i], Real(1e-300)));
            Real &a = m_alpha[i];
            if (m_set.viscosity_switch == ViscositySwitch::morris_monaghan) {
                // d alpha/dt = -(alpha - alpha_min)/tau + max(-div v, 0)(alpha_max - alpha),
                // integrated implicitly so that it stays in [alpha_min, alpha_max].
                const Real s = std::max(-m_divv[i], Real(0));
                a = (a + dt * (amin / tau + s * amax)) / (1 + dt * (1 / tau + s));
            } else {
                // Cullen & Dehnen (2010) as simplified by Price et al. (2018): the shock
                // indicator is the rate of compression growth.
                const Real ddivv = (m_divv[i] - m_divv_old[i]) / dt;
                const Real A = m_divv[i] < 0 ? std::max(-ddivv, Real(0)) : Real(0);
                const Real h2a = m_h[i] * m_h[i] * A;
                const Real aloc = amax * h2a / (h2a + m_c[i] * m_c[i]);
                if (aloc > a)
                    a = aloc;
                else
                    a = aloc + (a - aloc) * std::exp(-dt / tau);
                a = std::clamp(a, amin, amax);
                m_divv_old[i] = m_divv[i];
            }
        }
    }

    /// The first field of particle i that is not finite (or a density not > 0), or nullptr.
    const char *bad_field(std::size_t i) const {
        for (int a = 0; a < D; ++a) {
            if (!std::isfinite(m_x[i][a])) return "position";
            if (!std::isfinite(m_v[i][a])) return "velocity";
        }
        if (!std::isfinite(m_e[i])) return "internal energy";
        if (!std::isfinite(m_rho[i]) || !(m_rho[i] > 0)) return "density";
        if (!std::isfinite(m_h[i])) return "smoothing length";
        if (!std::isfinite(m_p[i])) return "pressure";
        return nullptr;
    }

    void check_finite() const {
        // The lowest index with a bad value, so that the message does not depend on threads.
        std::size_t first = m_n;
        const auto n = static_cast<std::ptrdiff_t>(m_n);
#pragma omp parallel for schedule(static) reduction(min : first) if (m_n > light_threshold)
        for (std::ptrdiff_t ii = 0; ii < n; ++ii)
            if (bad_field(std::size_t(ii)) != nullptr) first = std::min(first, std::size_t(ii));
        if (first < m_n)
            throw RunError(fmt::format("sph: non-finite {} of particle {} at step {}, t = {}",
                                       bad_field(first), m_id[first], m_step, m_t));
        if (!std::isfinite(m_dt_next) || !(m_dt_next > 0))
            throw RunError(
                fmt::format("sph: non-finite time step at step {}, t = {}", m_step, m_t));
    }

    Settings m_set;
    Box<D> m_box;
    std::array<Boundary, D> m_boundary;
    std::size_t m_n = 0; ///< real particles; entries beyond are mirror particles
    std::vector<Vec<D>> m_x, m_v, m_a, m_v_half;
    std::vector<Real> m_m, m_e, m_e_half, m_h, m_rho, m_omega, m_p, m_c, m_de, m_vsig;
    std::vector<Real> m_divv, m_curlv, m_divv_old, m_alpha, m_balsara, m_visc;
    std::vector<Real> m_alpha_u, m_lapu; ///< conductivity switch and its |lap u| source
    std::vector<ParticleId> m_id;
    std::vector<std::size_t> m_source;
    std::vector<PairData> m_pair;
    std::vector<std::uint32_t> m_walk; ///< visiting order of the pair loops (build_walk)
    std::vector<Candidates> m_scratch;
    // Candidate lists of the last density loop: per thread, and per particle where it lies.
    /// One thread's index list, on cache lines of its own: the threads append to their lists
    /// all the time, and vector headers side by side would share a line (false sharing).
    struct alignas(64) IndexList : std::vector<std::uint32_t> {};
    std::vector<IndexList> m_nb;
    std::vector<std::uint32_t> m_nb_thread, m_nb_count;
    std::vector<std::size_t> m_nb_begin;
    std::vector<Real> m_nb_radius;
    // Verlet lists over several steps (see compute_density).
    std::vector<IndexList> m_vl;
    std::vector<std::uint32_t> m_vl_thread, m_vl_count;
    std::vector<std::size_t> m_vl_begin;
    std::vector<Real> m_vl_radius;
    std::vector<Vec<D>> m_x_ref;
    Real m_skin = 0;
    bool m_verlet_valid = false;
    S m_search;
    S m_search_big; ///< only the particles with a large h
    std::vector<std::size_t> m_big_index;
    std::vector<Vec<D>> m_x_big;
    Real m_t = 0;
    Real m_dt_next = 0;
    long m_step = 0;
    bool m_sort_pending = true;
    StepStats m_stats;
};

} // namespace particula::sph
