#pragma once
// Density by summation and the smoothing length: every real particle solves
// rho_i(h_i) = m_i (eta/h_i)^D (Newton, bisection when Newton leaves the bracket), or sums once
// at a given h (a fixed h, or h from the density of the continuity equation), with the
// grad-h factor Omega (Springel & Hernquist, MNRAS 333 (2002) 649; Price, J. Comput. Phys. 231
// (2012) 759), div v and |curl v| from the same sweep.  A gather: particle i writes only its
// own entries, so the result does not depend on the number of threads.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include <fmt/format.h>
#include <omp.h>

#include "engine/common.hpp"
#include "engine/neighbour_cache.hpp"
#include "engine/particles.hpp"
#include "particula/core/box.hpp"
#include "particula/core/error.hpp"
#include "particula/methods/sph/settings.hpp"

namespace particula::sph::engine {

template <int D, class K, class S>
class DensitySolve {
public:
    DensitySolve(const Settings &set, const Box<D> &box, Particles<D> &p,
                 NeighbourCache<D, S> &cache, std::size_t n)
        : m_set(set), m_box(box), m_p(p), m_cache(cache), m_n(n), m_image(box) {}

    /// Solves every real particle's h (capped at search_h) and density, or with a given h (mode
    /// other than adaptive) sums once; the Verlet lists are sized by the median h, h_cell.
    /// Unless all_active, only the particles marked in the column `active` (the others keep
    /// their values).  Throws RunError when an h does not converge (naming the step and time).
    void run(DensityMode mode, Real search_h, Real h_cell, StepStats &stats, long step, Real time,
             bool all_active = true) {
        m_mode = mode;
        const std::size_t total = m_p.x.size();
        m_p.rho.resize(total);
        m_p.omega.resize(total);
        m_p.divv.resize(m_n);
        m_p.curlv.resize(m_n);
        m_p.h.resize(total);
        if (mode == DensityMode::continuity) m_p.drho.resize(m_n);
        m_cache.prepare(m_n);
        const bool usable = total == m_n && m_set.verlet_skin > 0;
        m_plan = m_cache.plan_verlet(std::span<const Vec<D>>(m_p.x.data(), m_n), m_box, usable,
                                     m_set.verlet_skin * K::support * h_cell,
                                     light_loop_threads(m_n), !all_active);
        stats.lists_rebuilt = stats.lists_rebuilt || m_plan.rebuild;
        stats.lists_reused = stats.lists_reused || m_plan.reuse;
        m_search_h = search_h;
        // Individual steps: the force loop's reach is covered too (see gather).
        m_force_reach =
            m_set.time_steps == TimeSteps::individual ? K::support * gather_factor * h_cell : 0;
        m_cache.build_walk(m_n);
        if (!all_active) m_cache.restrict_walk(m_p.active);
        const std::size_t count = m_cache.walk_size();
        if (m_plan.lazy) stats.lists_refreshed += refresh_lists();
        std::size_t pairs = 0, iterations = 0;
        bool failed = false;
        std::size_t failed_at = 0;
        const std::uint32_t *walk = m_cache.walk();
        const int chunk = NeighbourCache<D, S>::pair_chunk(count);
        const auto n = static_cast<std::ptrdiff_t>(count);
#pragma omp parallel reduction(+ : pairs, iterations) num_threads(pair_loop_threads <D>(count))
        {
            const auto thread = std::size_t(omp_get_thread_num());
            m_cache.begin_thread(thread, m_plan.rebuild);
            auto &c = m_cache.scratch(thread);
#pragma omp for schedule(dynamic, chunk)
            for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
                const auto i = std::size_t(walk[ii]);
                const Solution s =
                    mode == DensityMode::adaptive ? solve(i, thread, c) : sweep(i, thread, c);
                pairs += s.pairs;
                iterations += s.iterations;
                if (!s.converged && s.h < search_h) {
#pragma omp critical(sph_h_failed)
                    {
                        failed = true;
                        failed_at = i;
                    }
                }
                store(i, thread, c, s);
            }
            if (m_plan.rebuild && !all_active) build_rest_lists(thread);
        }
        if (m_plan.rebuild) m_cache.lists_built(std::span<const Vec<D>>(m_p.x.data(), m_n));
        stats.density_pairs = pairs;
        stats.h_iterations = iterations;
        if (failed)
            throw RunError(fmt::format(
                "sph: the smoothing length of particle {} did not converge in {} iterations at "
                "step {}, t = {} (raise sph.h_max_iterations or check the initial data)",
                m_p.id[failed_at], m_set.h_max_iterations, step, time));
    }

private:
    /// The gather radius of particle i's first gather in the h-rho solve and the sweep.
    Real first_gather_radius(std::size_t i) const {
        return K::support * std::min(gather_factor * m_p.h[i], m_search_h);
    }
    /// How far inside its radius particle i's Verlet list is complete: twice the largest
    /// displacement since the lists were built, or in a lazy step the bound of refresh_lists.
    Real list_slack(std::size_t i) const {
        return m_plan.lazy ? m_cache.lazy_slack[i] : 2 * m_plan.max_disp;
    }
    bool list_covers(std::size_t i, Real radius) const {
        return (radius + list_slack(i)) * (1 + Real(1e-12)) <= m_cache.verlet_radius(i);
    }

    /// Before the density loop of a lazy step (VerletPlan::lazy): each walked particle's
    /// slack (NeighbourCache::list_slack), and a new list for each one whose list no longer
    /// covers its first gather (built here, apart from the loop that reads the lists, as the
    /// storage of a thread may move when it grows).  A new list reaches the skin beyond the
    /// gather plus the longest path near it, so that it lasts until the paths there grow by a
    /// skin; where that path exceeds two skins, no list (a cell-list query).  Returns how many
    /// lists were built.
    std::size_t refresh_lists() {
        const std::uint32_t *walk = m_cache.walk();
        const auto count = static_cast<std::ptrdiff_t>(m_cache.walk_size());
        const int chunk = NeighbourCache<D, S>::pair_chunk(m_cache.walk_size());
        const Real skin = m_cache.skin();
        std::size_t built = 0;
#pragma omp parallel reduction(+ : built) num_threads(pair_loop_threads <D>(m_cache.walk_size()))
        {
            const auto thread = std::size_t(omp_get_thread_num());
#pragma omp for schedule(dynamic, chunk)
            for (std::ptrdiff_t k = 0; k < count; ++k) {
                const std::size_t i = walk[k];
                const Real radius = first_gather_radius(i);
                Real &slack = m_cache.lazy_slack[i];
                slack = m_cache.verlet_radius(i) > 0 ? m_cache.list_slack(i, m_p.x[i])
                                                     : std::numeric_limits<Real>::infinity();
                if (list_covers(i, radius)) continue;
                const Real reach = std::max(radius, m_force_reach);
                const Real near = m_cache.near_path(m_p.x[i], reach + 3 * skin);
                if (near > 2 * skin) {
                    slack = std::numeric_limits<Real>::infinity();
                    continue;
                }
                m_cache.build_verlet_list(i, thread, m_p.x[i], reach + skin + near,
                                          [](std::size_t, const Vec<D> &, Real) {});
                slack = near;
                ++built;
            }
        }
        return built;
    }

    /// In a step of the active particles that rebuilds the Verlet lists: the lists of the
    /// others (every list is built at the same positions), as wide as their density gather.
    void build_rest_lists(std::size_t thread) {
        const auto rest = m_cache.rest();
        const auto count = static_cast<std::ptrdiff_t>(rest.size());
        const int chunk = NeighbourCache<D, S>::pair_chunk(rest.size());
#pragma omp for schedule(dynamic, chunk)
        for (std::ptrdiff_t k = 0; k < count; ++k) {
            const std::size_t i = rest[std::size_t(k)];
            m_cache.build_verlet_list(i, thread, m_p.x[i],
                                      std::max(first_gather_radius(i), m_force_reach) +
                                          m_cache.skin(),
                                      [](std::size_t, const Vec<D> &, Real) {});
        }
    }

    /// The kernel sums of one particle at one h.
    struct Sums {
        Real rho = 0, dwdh = 0, divv = 0;
        std::array<Real, 3> curl{0, 0, 0};
        std::size_t inside = 0;
    };
    /// One particle's accepted h with its sums.
    struct Solution {
        Real h = 0;
        Sums sums;
        std::size_t count = 0; ///< candidates of the last gather
        std::size_t pairs = 0, iterations = 0;
        Real gather_radius = 0;
        bool converged = false;
        bool from_list = false; ///< the candidates came from i's Verlet list
    };

    /// Newton iterations on h, gathering candidates again only when h outgrows the last gather.
    Solution solve(std::size_t i, std::size_t thread, Candidates<D> &c) const {
        const Real support = K::support;
        Solution s;
        Real h = m_p.h[i];
        const Real mi = m_p.m[i];
        Real h_lo = 0, h_hi = std::numeric_limits<Real>::infinity();
        Real gather_h = 0;
        for (int it = 0; it < m_set.h_max_iterations; ++it) {
            if (support * h > support * gather_h) {
                // Gather the candidates once for a range of h.
                gather_h = std::min(gather_factor * h, m_search_h);
                if (h > gather_h) h = gather_h;
                s.gather_radius = std::min(support * gather_h, support * m_search_h);
                s.from_list = gather(i, thread, s.gather_radius, c);
                if (!s.from_list) s.gather_radius = std::max(s.gather_radius, m_force_reach);
            }
            ++s.iterations;
            s.sums = kernel_sums(c, h);
            s.count = c.size();
            s.pairs = s.sums.inside;
            const Real rho_h = mi * pow_d<D>(m_set.eta / h);
            const Real f = s.sums.rho - rho_h;
            const Real fp = s.sums.dwdh + Real(D) * rho_h / h;
            if (f < 0)
                h_lo = std::max(h_lo, h);
            else
                h_hi = std::min(h_hi, h);
            Real h_new = fp > 0 ? h - f / fp : -1;
            if (!(h_new > h_lo && h_new < h_hi))
                h_new = std::isfinite(h_hi) ? Real(0.5) * (h_lo + h_hi) : Real(1.5) * h;
            if (h_new > m_search_h) h_new = m_search_h;
            if (std::abs(h_new - h) / h < m_set.h_tolerance) {
                s.converged = true;
                break;
            }
            if (h_new >= m_search_h && h >= m_search_h) break; // hit the search cap
            h = h_new;
        }
        s.h = h;
        return s;
    }

    /// The sums at particle i's given h, in one gather (as wide as the h-rho solve's, so that
    /// the force loop finds its neighbours among the kept candidates).
    Solution sweep(std::size_t i, std::size_t thread, Candidates<D> &c) const {
        Solution s;
        s.h = m_p.h[i];
        s.gather_radius = K::support * std::min(gather_factor * s.h, m_search_h);
        s.from_list = gather(i, thread, s.gather_radius, c);
        if (!s.from_list) s.gather_radius = std::max(s.gather_radius, m_force_reach);
        s.sums = kernel_sums(c, s.h);
        s.count = c.size();
        s.pairs = s.sums.inside;
        s.iterations = 1;
        s.converged = true;
        return s;
    }

    /// Fills c with the particles within `radius` of particle i (index, x_i - x_j, r, 1/r, m_j,
    /// v_j - v_i): from its Verlet list where that covers the radius, building the list in a
    /// rebuild step, else from the cell list.  Returns whether a Verlet list was used.  With
    /// individual steps a new list, or the cell-list query, reaches the force loop's radius
    /// (K::support gather_factor times the median h) where that is larger, so that the force
    /// loop of a particle with a small h (a compressed shell, which steps most often) needs no
    /// query of its own; the particles beyond `radius` add exact zeros to the sums.
    bool gather(std::size_t i, std::size_t thread, Real radius, Candidates<D> &c) const {
        const Vec<D> xi = m_p.x[i], vi = m_p.v[i];
        const Real reach = std::max(radius, m_force_reach);
        const Real r2_gather = radius * radius;
        c.clear();
        auto take = [&](std::size_t j, const Vec<D> &dx, Real r2) {
            c.push(std::uint32_t(j), dx, r2, m_p.m[j], m_p.v[j] - vi);
        };
        bool from_list = true;
        if (m_plan.reuse && list_covers(i, radius)) {
            // Every particle now within the radius is in the list; then the masses and
            // velocities of those inside.
            const auto list = m_cache.verlet_list(i);
            filter_candidates<D>(
                list.data(), list.size(), xi, m_image,
                [&](std::uint32_t j) -> const Vec<D> & { return m_p.x[j]; },
                [&](std::uint32_t, Real r2) { return r2 < r2_gather; }, c);
            const std::size_t inside = c.n;
            const std::uint32_t *cj = c.j.data();
            Real *cm = c.m.data();
            for (std::size_t k = 0; k < inside; ++k) {
                const std::size_t j = cj[k];
                cm[k] = m_p.m[j];
                for (int a = 0; a < D; ++a) c.dv[std::size_t(a)][k] = m_p.v[j][a] - vi[a];
            }
        } else if (m_plan.rebuild) {
            m_cache.build_verlet_list(i, thread, xi, reach + m_cache.skin(),
                                      [&](std::size_t j, const Vec<D> &dx, Real r2) {
                                          if (r2 < r2_gather) take(j, dx, r2);
                                      });
        } else {
            from_list = false;
            m_cache.grid.for_each_neighbour(xi, reach, take);
        }
        c.finish();
        return from_list;
    }

    /// One sweep gives W and dW/dh, which share f(q) (sigma f / h^D and
    /// -sigma (D f + q f') / h^(D+1)), and div v and curl v at this h: when this h is accepted,
    /// no second sweep is needed.
    static Sums kernel_sums(const Candidates<D> &c, Real h) {
        const Real inv_h = 1 / h;
        const Real q_max = K::support;
        Real sf = 0, sdf = 0, sdv = 0, sc0 = 0, sc1 = 0, sc2 = 0;
        std::size_t inside = 0;
        const std::size_t count = c.size();
        const Real *cr = c.r.data(), *cinv = c.inv_r.data(), *cm = c.m.data();
        const Real *dx0 = c.dx[0].data(), *dv0 = c.dv[0].data();
        const Real *dx1 = D > 1 ? c.dx[1].data() : dx0, *dv1 = D > 1 ? c.dv[1].data() : dv0;
        const Real *dx2 = D > 2 ? c.dx[2].data() : dx0, *dv2 = D > 2 ? c.dv[2].data() : dv0;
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
        const Real inv_hd = pow_d<D>(inv_h);
        Sums s;
        s.rho = K::sigma() * sf * inv_hd;
        s.dwdh = -K::sigma() * sdf * inv_hd * inv_h;
        const Real gnorm = K::sigma() * inv_hd * inv_h;
        s.divv = sdv * gnorm;
        s.curl = {sc0 * gnorm, sc1 * gnorm, sc2 * gnorm};
        s.inside = inside;
        return s;
    }

    /// Writes particle i's h, density (or drho/dt), Omega, div v, |curl v| and its kept
    /// candidates.
    void store(std::size_t i, std::size_t thread, const Candidates<D> &c, const Solution &s) {
        const Real h = s.h;
        m_p.h[i] = h;
        // sums.divv = -sum_j m_j (v_i - v_j) . grad W_ij = -drho_i/dt.
        if (m_mode == DensityMode::continuity)
            m_p.drho[i] = -s.sums.divv;
        else
            m_p.rho[i] = s.sums.rho;
        const Real rho_s = m_p.rho[i];
        if (s.from_list)
            m_cache.keep_verlet(i, list_slack(i));
        else
            m_cache.keep_candidates(i, thread, c, s.count, s.gather_radius);
        // Omega = 1 - (dh/drho) sum m_j dW/dh with dh/drho = -h/(D rho).
        m_p.omega[i] = m_mode == DensityMode::adaptive && uses_omega(m_set)
                           ? 1 + h / (Real(D) * rho_s) * s.sums.dwdh
                           : Real(1);
        const Real norm_factor = 1 / (m_p.omega[i] * rho_s);
        m_p.divv[i] = s.sums.divv * norm_factor;
        m_p.curlv[i] = curl_norm<D>(s.sums.curl) * norm_factor;
    }

    const Settings &m_set;
    const Box<D> &m_box;
    Particles<D> &m_p;
    NeighbourCache<D, S> &m_cache;
    std::size_t m_n;
    MinimumImage<D> m_image;
    VerletPlan m_plan;
    Real m_search_h = 0;
    Real m_force_reach = 0; ///< the smallest reach of a new list or query (individual steps)
    DensityMode m_mode = DensityMode::adaptive;
};

} // namespace particula::sph::engine
