#pragma once
// The pair loop for accelerations, energy rates and signal velocities: pressure force and
// p dV work (the lecture's symmetric form or the grad-h form of Springel & Hernquist 2002 and
// Price 2012), Monaghan (1997) viscosity in the signal-velocity form with its heating, Price
// (2008) conductivity, and the per-particle time-step criterion.  A gather: particle i writes
// only its own entries.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include <omp.h>

#include "engine/common.hpp"
#include "engine/neighbour_cache.hpp"
#include "engine/particles.hpp"
#include "engine/time_step.hpp"
#include "particula/core/box.hpp"
#include "particula/methods/sph/settings.hpp"

namespace particula::sph::engine {

/// What the force loop reads of a neighbour, in one place (two cache lines in 3D) rather than
/// in a dozen arrays; with 1/h and p/(Omega rho^2) precomputed.
template <int D>
struct alignas(64) PairData {
    Vec<D> x, v;
    Real inv_h, m, rho, pterm, c, visc, p, e, alpha_u;
};

/// One particle's sums over its neighbours.
template <int D>
struct PairTotals {
    Vec<D> acc{};
    Real de = 0;
    Real vsig_max = 0;
    Real lapu = 0; ///< lap u for the conductivity switch (Brookshaw 1985)
};

template <int D, class K, class S>
class ForceLoop {
public:
    ForceLoop(const Settings &set, const Box<D> &box, Particles<D> &p, NeighbourCache<D, S> &cache,
              std::vector<PairData<D>> &pair, std::size_t n)
        : m_set(set), m_p(p), m_cache(cache), m_pair(pair), m_n(n), m_image(box), m_box(box) {}

    /// Forces on the real particles of the density loop's walk (all, the active ones, or the
    /// computed ones of a distributed run) from every particle and mirror particle; h_median
    /// sizes the main grid's reach, h_max (0: the largest h here) the coarse grid.  Returns the
    /// smallest time-step criterion of those.  keep_neighbours: each one's neighbours are kept
    /// in the cache (NeighbourCache::force_neighbours).
    Real run(Real h_median, StepStats &stats, Real h_max = 0, bool keep_neighbours = false) {
        fill_pair_data();
        if (keep_neighbours) m_cache.begin_force_neighbours(m_n);
        m_p.a.resize(m_n);
        m_p.de.resize(m_n);
        m_p.vsig.resize(m_n);
        m_p.lapu.resize(m_n);
        const std::size_t total = m_p.x.size();
        const Real hmax_all = h_max > 0 ? h_max : max_h(m_p, total);
        // Particles with h above h_big are also put in a coarse grid of their own.
        m_h_big = std::min(hmax_all, gather_factor * h_median);
        m_big_radius = K::support * hmax_all;
        m_has_big = m_cache.build_big_grid(std::span<const Vec<D>>(m_p.x.data(), total),
                                           std::span<const Real>(m_p.h.data(), total), m_h_big,
                                           m_box, K::support * hmax_all);
        std::size_t pairs = 0, queries = 0;
        Real dt_min = std::numeric_limits<Real>::infinity();
        const double t_force = omp_get_wtime();
        const std::size_t count = m_cache.walk_size();
        const auto n = static_cast<std::ptrdiff_t>(count);
        const std::uint32_t *walk = m_cache.walk();
        const int chunk = NeighbourCache<D, S>::pair_chunk(count);
#pragma omp parallel reduction(+ : pairs, queries) reduction(min : dt_min) num_threads(pair_loop_threads<D>(count))
        {
            const auto thread = std::size_t(omp_get_thread_num());
            auto &c = m_cache.scratch(thread);
#pragma omp for schedule(dynamic, chunk)
            for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
                const auto i = std::size_t(walk[ii]);
                queries += gather(i, c) ? 1u : 0u;
                if (keep_neighbours) m_cache.keep_force_neighbours(i, thread, c.j.data(), c.size());
                pairs += c.size();
                const PairData<D> &di = m_pair[i];
                const PairTotals<D> t = sums(di, c);
                m_p.a[i] = t.acc;
                m_p.de[i] = t.de;
                m_p.vsig[i] = t.vsig_max;
                m_p.lapu[i] = t.lapu;
                dt_min = std::min(dt_min, particle_time_step(m_set, m_p.h[i], t.vsig_max, t.acc));
            }
        }
        stats.force_pairs = pairs;
        stats.force_queries = queries;
        stats.force_seconds = omp_get_wtime() - t_force;
        return dt_min;
    }

private:
    /// Per-particle factors of the pair terms, so that the pair loop divides only by r and by
    /// the mean density: 1/h and the pressure term p/(Omega rho^2).
    void fill_pair_data() {
        const std::size_t total = m_p.x.size();
        const bool gradh = m_set.scheme == Scheme::gradh;
        // No conductivity for the isothermal EOS (e is the placeholder c^2 there).
        const bool ideal = m_set.eos == Eos::ideal;
        m_pair.resize(total);
        const auto n_total = static_cast<std::ptrdiff_t>(total);
#pragma omp parallel for schedule(static) num_threads(light_loop_threads(m_n))
        for (std::ptrdiff_t ii = 0; ii < n_total; ++ii) {
            const auto i = std::size_t(ii);
            const Real rho = m_p.rho[i];
            PairData<D> &d = m_pair[i];
            d.x = m_p.x[i];
            d.v = m_p.v[i];
            d.inv_h = 1 / m_p.h[i];
            d.m = m_p.m[i];
            d.rho = rho;
            d.pterm = gradh ? m_p.p[i] / (m_p.omega[i] * rho * rho) : m_p.p[i] / (rho * rho);
            d.c = m_p.c[i];
            d.visc = m_p.visc[i];
            d.p = m_p.p[i];
            d.e = m_p.e[i];
            d.alpha_u = ideal ? m_p.alpha_u[i] : Real(0);
        }
    }

    /// Fills c with every j with r < support max(h_i, h_j), once: from the main grid (or i's
    /// kept density candidates where they cover the radius) those within support max(h_i,
    /// h_big), from the coarse grid the large-h ones beyond that.  Returns whether a new
    /// cell-list query was needed.
    bool gather(std::size_t i, Candidates<D> &c) const {
        const PairData<D> *pd = m_pair.data();
        const Vec<D> &xi = pd[i].x;
        const Real hi = m_p.h[i];
        const Real support2 = K::support * K::support;
        const Real radius = K::support * std::max(hi, m_h_big);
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
        bool queried = false;
        if (radius <= m_cache.kept_radius(i)) {
            // The density loop's candidates cover the radius: the same particles in the same
            // order as a new query.
            filter_candidates<D>(
                m_cache.kept_list(i), m_cache.kept_count(i), xi, m_image,
                [&](std::uint32_t j) -> const Vec<D> & { return pd[j].x; },
                [&](std::uint32_t j, Real r2) {
                    const Real inv_hj = pd[j].inv_h;
                    return (r2 < r2_max) & ((r2 < r2_own) | (r2 * inv_hj * inv_hj < support2)) &
                           (j != i);
                },
                c);
        } else {
            queried = true;
            m_cache.grid.for_each_neighbour(xi, radius,
                                            [&](std::size_t j, const Vec<D> &dx, Real r2) {
                                                if (r2 < r2_max) keep(j, dx, r2);
                                            });
        }
        if (m_has_big)
            m_cache.big_grid.for_each_neighbour(xi, m_big_radius,
                                                [&](std::size_t k, const Vec<D> &dx, Real r2) {
                                                    if (r2 < r2_max) return; // found above
                                                    keep(m_cache.big_index[k], dx, r2);
                                                });
        c.finish();
        return queried;
    }

    /// The pair sums of the scheme and energy equation chosen, each a loop of its own.
    PairTotals<D> sums(const PairData<D> &di, const Candidates<D> &c) const {
        const bool own = energy_form(m_set) == EnergyForm::own;
        if (m_set.scheme == Scheme::gradh)
            return own ? pair_sums<true, true>(di, c) : pair_sums<true, false>(di, c);
        return own ? pair_sums<false, true>(di, c) : pair_sums<false, false>(di, c);
    }

    /// The pair terms of particle i over its neighbours c (index, x_i - x_j, r, 1/r).  One pass
    /// without branches over arrays, so that it vectorises.  OwnEnergy: p dV work with the
    /// particle's own p_i/rho_i^2, else with the neighbour's p_j/rho_j^2.
    template <bool GradH, bool OwnEnergy>
    PairTotals<D> pair_sums(const PairData<D> &di, const Candidates<D> &c) const {
        const PairData<D> *pd = m_pair.data();
        const std::uint32_t *cj = c.j.data();
        const Real *cr = c.r.data(), *cinv = c.inv_r.data();
        const Real *dx0 = c.dx[0].data();
        const Real *dx1 = D > 1 ? c.dx[1].data() : dx0;
        const Real *dx2 = D > 2 ? c.dx[2].data() : dx0;
        const std::size_t count = c.size();
        const Real beta = m_set.beta;
        const Real inv_hi = di.inv_h, rhoi = di.rho, ci = di.c;
        const Real gnorm_i = K::sigma() * pow_d<D>(inv_hi) * inv_hi;
        const Real pi_term = di.pterm, vci = di.visc, pi = di.p, ei = di.e, aui = di.alpha_u;
        Real a0 = 0, a1 = 0, a2 = 0, de_press = 0, de_diss = 0, lapu = 0;
        Real vsig_max = 2 * ci;
#pragma omp simd reduction(+ : a0, a1, a2, de_press, de_diss, lapu) reduction(max : vsig_max)
        for (std::size_t k = 0; k < count; ++k) {
            const PairData<D> &pj = pd[cj[k]];
            const Real r = cr[k], inv_r = cinv[k];
            const Real gi = K::df(r * inv_hi) * gnorm_i * inv_r;
            const Real inv_hj = pj.inv_h;
            const Real gj = K::df(r * inv_hj) * (K::sigma() * pow_d<D>(inv_hj) * inv_hj) * inv_r;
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
                if constexpr (OwnEnergy)
                    de_press += mj * pi_term * gi * vdx;
                else
                    de_press += mj * pj.pterm * gj * vdx;
            } else {
                fp = mj * (pi_term + pj.pterm) * gbar;
                if constexpr (OwnEnergy)
                    de_press += mj * pi_term * gbar * vdx;
                else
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
        PairTotals<D> t;
        t.acc[0] = a0;
        if constexpr (D > 1) t.acc[1] = a1;
        if constexpr (D > 2) t.acc[2] = a2;
        t.de = de_press + de_diss;
        t.vsig_max = vsig_max;
        t.lapu = 2 * lapu;
        return t;
    }

    const Settings &m_set;
    Particles<D> &m_p;
    NeighbourCache<D, S> &m_cache;
    std::vector<PairData<D>> &m_pair;
    std::size_t m_n;
    MinimumImage<D> m_image;
    const Box<D> &m_box;
    Real m_h_big = 0, m_big_radius = 0;
    bool m_has_big = false;
};

} // namespace particula::sph::engine
