#pragma once
// What the SPH engine keeps of its neighbour searches between the loops and the steps: the
// cell lists (one for the bulk, one for the few particles with a large h), the order in which
// the pair loops visit the particles, each particle's candidate list from the density loop
// (for the force loop), and the Verlet lists reused over several steps.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include <omp.h>

#include "engine/candidates.hpp"
#include "particula/core/box.hpp"
#include "particula/core/error.hpp"
#include "particula/core/vec.hpp"
#include "particula/io/state.hpp"

namespace particula::sph::engine {

/// Whether the density loop builds, walks or ignores the Verlet lists in this step.
struct VerletPlan {
    bool rebuild = false;
    bool reuse = false;
    Real max_disp = 0; ///< largest displacement since the lists were built
    /// A step of the active particles only (individual time steps) past the point of a
    /// rebuild: each active particle's list is rebuilt on its own when it no longer covers
    /// its gather radius, the others kept (see list_slack).
    bool lazy = false;
};

template <int D, class S>
class NeighbourCache {
public:
    /// Entries of list_owner from here on name a thread's Verlet lists rather than its kept
    /// candidate lists.
    static constexpr std::uint32_t from_verlet = 1u << 16;
    /// Columns of this many cells across for the order of the pair loops (build_walk).
    static constexpr std::size_t walk_tile = 8;

    /// One thread's index list, on cache lines of its own: the threads append to their lists
    /// all the time, and vector headers side by side would share a line (false sharing).
    struct alignas(64) IndexList : std::vector<std::uint32_t> {};

    S grid;                             ///< cell list of every particle (real and mirror)
    S big_grid;                         ///< only the particles with a large h
    std::vector<std::size_t> big_index; ///< big_grid's entry k is particle big_index[k]
    /// Which of the n real particles the pair loops compute (empty: all of them).  In a
    /// distributed run the others are halo copies of particles another process computes:
    /// neighbours, never walked.
    std::vector<unsigned char> computed;
    /// Per real particle, in a lazy step: how far inside its radius its Verlet list is
    /// complete (infinite: no list in use), set before the density loop.
    std::vector<Real> lazy_slack;
    /// In a distributed run: replaces each of `count` values by its largest over every process
    /// (set by the distributed solver), so that every process decides alike when the Verlet
    /// lists are rebuilt and which lists still cover a radius; empty on one process.
    void (*max_over_processes)(Real *values, int count) = nullptr;

    /// Sizes the per-thread and per-particle arrays of the density loop.
    void prepare(std::size_t n) {
        m_kept.resize(std::size_t(std::max(1, omp_get_max_threads())));
        m_scratch.resize(m_kept.size());
        m_owner.resize(n);
        m_begin.resize(n);
        m_count.resize(n);
        m_radius.resize(n);
        lazy_slack.resize(n);
    }
    Candidates<D> &scratch(std::size_t thread) { return m_scratch[thread]; }

    /// Verlet lists: candidates within the gather radius plus a skin at the positions x_ref,
    /// valid while the particles have moved less than the skin allows.  They are rebuilt when
    /// half the skin is used up and after a reordering; not used with mirror particles (their
    /// set changes every step).  A step of the active particles only (partial) past that point
    /// goes on with the old lists (lazy, until the next full rebuild), each one checked against
    /// the paths of the particles near it (list_slack).
    VerletPlan plan_verlet(std::span<const Vec<D>> x, const Box<D> &box, bool usable,
                           Real skin_length, int threads, bool partial = false) {
        VerletPlan plan;
        const std::size_t n = x.size();
        if (usable && m_verlet_valid) {
            Real max_disp = 0;
            const bool has_last = m_x_last.size() == n && m_path.size() == n;
            const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) reduction(max : max_disp) num_threads(threads)
            for (std::ptrdiff_t i = 0; i < count; ++i) {
                const auto k = std::size_t(i);
                max_disp = std::max(max_disp, norm2(box.separation(x[k], m_x_ref[k])));
                if (has_last) m_path[k] += std::sqrt(norm2(box.separation(x[k], m_x_last[k])));
            }
            if (max_over_processes != nullptr) max_over_processes(&max_disp, 1);
            plan.max_disp = std::sqrt(max_disp);
        }
        if (usable) m_x_last.assign(x.begin(), x.end());
        plan.rebuild = usable && (!m_verlet_valid || 4 * plan.max_disp > m_skin || m_lazy);
        // Lists rebuilt one by one leave the old ones in the storage: a full rebuild once it
        // holds three times what the last one built.
        if (plan.rebuild && partial && m_verlet_valid && stored() < 3 * m_built) {
            plan.rebuild = false;
            plan.lazy = true;
            m_lazy = true;
            cell_paths(n, box);
        }
        plan.reuse = usable && m_verlet_valid && !plan.rebuild;
        if (plan.rebuild) {
            plan.max_disp = 0;
            m_skin = skin_length;
            m_lazy = false;
            m_vl.resize(std::max(m_vl.size(), m_kept.size()));
            m_vl_thread.resize(n);
            m_vl_begin.resize(n);
            m_vl_count.resize(n);
            m_vl_radius.assign(n, 0);
            m_path.assign(n, 0);
            m_vl_path.assign(n, 0);
        }
        return plan;
    }
    /// A lazy step: a bound on how far particle i and any particle now near it have moved
    /// since i's list was built (the path of i since then, and the longest path since the last
    /// full rebuild of the particles in the cells within its list's radius), so that every
    /// particle now within verlet_radius(i) - list_slack(i) of i is in its list.
    Real list_slack(std::size_t i, const Vec<D> &xi) const {
        return m_path[i] - m_vl_path[i] + near_path(xi, m_vl_radius[i]);
    }
    /// The longest path since the last full rebuild of the particles in the cells within
    /// `radius` of x (after a lazy plan_verlet).
    Real near_path(const Vec<D> &x, Real radius) const {
        const std::size_t c = grid.cell_of(x);
        const auto nc = grid.cells_per_axis();
        std::array<std::ptrdiff_t, 3> at{0, 0, 0}, lo{0, 0, 0}, hi{0, 0, 0}, size{1, 1, 1};
        std::size_t rest = c;
        for (int a = 0; a < D; ++a) {
            const auto ua = std::size_t(a);
            size[ua] = std::ptrdiff_t(nc[ua]);
            at[ua] = std::ptrdiff_t(rest % nc[ua]);
            rest /= nc[ua];
            const auto reach = std::ptrdiff_t(std::ceil(radius / grid.cell_side(a)));
            lo[ua] = at[ua] - reach;
            hi[ua] = at[ua] + reach;
            if (m_periodic[ua] && 2 * reach + 1 >= size[ua]) lo[ua] = 0, hi[ua] = size[ua] - 1;
            if (!m_periodic[ua])
                lo[ua] = std::max<std::ptrdiff_t>(lo[ua], 0),
                hi[ua] = std::min(hi[ua], size[ua] - 1);
        }
        auto wrap = [&](std::ptrdiff_t k, std::size_t ua) {
            return k < 0 ? k + size[ua] : (k >= size[ua] ? k - size[ua] : k);
        };
        Real longest = 0;
        for (std::ptrdiff_t z = lo[2]; z <= hi[2]; ++z)
            for (std::ptrdiff_t y = lo[1]; y <= hi[1]; ++y) {
                const std::ptrdiff_t row = (wrap(z, 2) * size[1] + wrap(y, 1)) * size[0];
                for (std::ptrdiff_t xx = lo[0]; xx <= hi[0]; ++xx)
                    longest = std::max(longest, m_cell_path[std::size_t(row + wrap(xx, 0))]);
            }
        return longest;
    }
    Real skin() const { return m_skin; }
    /// After a density loop that rebuilt the lists: their reference positions.
    void lists_built(std::span<const Vec<D>> x) {
        m_x_ref.assign(x.begin(), x.end());
        m_verlet_valid = true;
        m_built = stored();
    }
    /// The particles were reordered: the lists hold the old indices.
    void invalidate() { m_verlet_valid = false; }

    /// Checkpoints: what outlives a step, the Verlet lists (each particle's list, wherever a
    /// thread keeps it), their radii, reference positions and skin.  A list's order is the order
    /// of the sums over it, so the lists are saved rather than rebuilt.
    void save_lists(io::StateWriter &w) const {
        w.value("sph.verlet_valid", m_verlet_valid);
        w.value("sph.verlet_skin", m_skin);
        w.array("sph.verlet_x_ref", m_x_ref);
        w.array("sph.verlet_radius", m_vl_radius);
        // Entries not computed (the halo of a distributed run) have no lists of their own.
        std::vector<std::uint32_t> count(m_vl_count), flat;
        for (std::size_t i = 0; i < count.size(); ++i)
            if (!computed.empty() && computed[i] == 0) count[i] = 0;
        w.array("sph.verlet_count", count);
        if (m_verlet_valid)
            for (std::size_t i = 0; i < count.size(); ++i)
                if (count[i] > 0) {
                    const auto list = verlet_list(i);
                    flat.insert(flat.end(), list.begin(), list.end());
                }
        w.array("sph.verlet_lists", flat);
        // Individual time steps rebuild lists one by one: the paths of the particles and where
        // each list was built, and the storage's size, which decides the next full rebuild (old
        // lists included).
        w.array("sph.verlet_path", m_path);
        w.array("sph.verlet_path_built", m_vl_path);
        w.array("sph.verlet_x_last", m_x_last);
        w.value("sph.verlet_storage", std::array<std::size_t, 2>{stored(), m_built});
        w.value("sph.verlet_lazy", m_lazy);
    }
    /// Restores what save_lists wrote, all lists in the first thread's storage.
    void load_lists(io::StateReader &r) {
        m_verlet_valid = r.value<bool>("sph.verlet_valid");
        m_skin = r.value<Real>("sph.verlet_skin");
        r.array_into("sph.verlet_x_ref", m_x_ref);
        r.array_into("sph.verlet_radius", m_vl_radius);
        const std::size_t n = m_vl_radius.size();
        r.array_into("sph.verlet_count", m_vl_count, n);
        m_vl.assign(std::size_t(std::max(1, omp_get_max_threads())), IndexList{});
        r.array_into("sph.verlet_lists", static_cast<std::vector<std::uint32_t> &>(m_vl[0]));
        m_vl_thread.assign(n, 0);
        m_vl_begin.resize(n);
        std::size_t begin = 0;
        for (std::size_t i = 0; i < n; ++i) {
            m_vl_begin[i] = begin;
            begin += m_vl_count[i];
        }
        if (m_verlet_valid && (begin != m_vl[0].size() || m_x_ref.size() != n))
            throw InputError("sph: the checkpoint's Verlet lists do not match their counts");
        r.array_into("sph.verlet_path", m_path);
        r.array_into("sph.verlet_path_built", m_vl_path);
        r.array_into("sph.verlet_x_last", m_x_last);
        const auto storage = r.value<std::array<std::size_t, 2>>("sph.verlet_storage");
        if (storage[0] < m_vl[0].size())
            throw InputError("sph: the checkpoint's Verlet storage is smaller than its lists");
        m_vl[0].resize(storage[0], 0); // the old lists' place, as the saved run held it
        m_built = storage[1];
        m_lazy = r.value<bool>("sph.verlet_lazy");
    }

    /// Checkpoints between two blocks of individual time steps: the next block's limiter walks
    /// every particle's kept candidates before any density loop, so the first n lists are
    /// saved (all of them fresh then: the last step of a block has every particle active).
    /// n = 0 saves none.
    void save_kept(io::StateWriter &w, std::size_t n) const {
        std::vector<std::uint32_t> flat;
        for (std::size_t i = 0; i < n; ++i)
            flat.insert(flat.end(), kept_list(i), kept_list(i) + m_count[i]);
        w.array("sph.kept_count",
                std::vector<std::uint32_t>(m_count.begin(), m_count.begin() + std::ptrdiff_t(n)));
        w.array("sph.kept_lists", flat);
    }
    /// Restores what save_kept wrote, all lists in the first thread's storage.
    void load_kept(io::StateReader &r) {
        std::vector<std::uint32_t> count, flat;
        r.array_into("sph.kept_count", count);
        r.array_into("sph.kept_lists", flat);
        if (count.empty()) return;
        if (m_kept.empty()) m_kept.resize(1);
        m_owner.assign(count.size(), 0);
        m_begin.resize(count.size());
        std::size_t begin = 0;
        for (std::size_t i = 0; i < count.size(); ++i) {
            m_begin[i] = begin;
            begin += count[i];
        }
        if (begin != flat.size())
            throw InputError("sph: the checkpoint's candidate lists do not match their counts");
        m_count = std::move(count);
        static_cast<std::vector<std::uint32_t> &>(m_kept[0]) = std::move(flat);
    }

    /// At the start of a thread's share of the density loop.
    void begin_thread(std::size_t thread, bool rebuild) {
        m_kept[thread].clear();
        if (rebuild) m_vl[thread].clear();
    }
    /// Radius within which particle i's Verlet list is complete (0 before it is built).
    Real verlet_radius(std::size_t i) const { return m_vl_radius[i]; }
    /// Particle i's Verlet list.
    std::span<const std::uint32_t> verlet_list(std::size_t i) const {
        return {m_vl[m_vl_thread[i]].data() + m_vl_begin[i], m_vl_count[i]};
    }
    /// Builds particle i's Verlet list in the thread's storage: every particle within `radius`
    /// of xi, in the grid's order; calls take(j, dx, r2) for each.
    template <class Take>
    void build_verlet_list(std::size_t i, std::size_t thread, const Vec<D> &xi, Real radius,
                           Take &&take) {
        auto &vl = m_vl[thread];
        m_vl_thread[i] = std::uint32_t(thread);
        m_vl_begin[i] = vl.size();
        m_vl_radius[i] = radius;
        m_vl_path[i] = m_path[i];
        grid.for_each_neighbour(xi, radius, [&](std::size_t j, const Vec<D> &dx, Real r2) {
            vl.push_back(std::uint32_t(j));
            take(j, dx, r2);
        });
        m_vl_count[i] = std::uint32_t(vl.size() - m_vl_begin[i]);
    }

    /// The force loop's candidates of particle i are its Verlet list: every particle now within
    /// its radius less the slack (twice the largest displacement, or list_slack) is in it.
    /// (Walking the list itself rather than a copy of the candidates saves a copy of every
    /// list each step.)
    void keep_verlet(std::size_t i, Real slack) {
        m_owner[i] = from_verlet + m_vl_thread[i];
        m_begin[i] = m_vl_begin[i];
        m_count[i] = m_vl_count[i];
        m_radius[i] = (m_vl_radius[i] - slack) * (1 - Real(1e-12));
    }
    /// The force loop's candidates of particle i are a copy of the first `count` of c, complete
    /// within `radius`.
    void keep_candidates(std::size_t i, std::size_t thread, const Candidates<D> &c,
                         std::size_t count, Real radius) {
        auto &kept = m_kept[thread];
        m_owner[i] = std::uint32_t(thread);
        m_begin[i] = kept.size();
        m_count[i] = std::uint32_t(count);
        m_radius[i] = radius;
        kept.insert(kept.end(), c.j.begin(), c.j.begin() + std::ptrdiff_t(count));
    }
    /// Individual steps: the force loop's neighbours of the particles it computes, for the
    /// time-step limiter.  begin_force_neighbours(n) before the loop; a particle's list is
    /// valid until the next force loop that does not compute it.
    void begin_force_neighbours(std::size_t n) {
        m_fn.resize(std::max(m_fn.size(), m_kept.size()));
        for (auto &list : m_fn) list.clear();
        m_fn_thread.resize(n);
        m_fn_begin.resize(n);
        m_fn_count.resize(n);
    }
    void keep_force_neighbours(std::size_t i, std::size_t thread, const std::uint32_t *j,
                               std::size_t count) {
        auto &list = m_fn[thread];
        m_fn_thread[i] = std::uint32_t(thread);
        m_fn_begin[i] = list.size();
        m_fn_count[i] = std::uint32_t(count);
        list.insert(list.end(), j, j + count);
    }
    /// Empty for a particle no force loop has kept (beyond the arrays of the last one: a
    /// distributed run's walk after its halo grew, with a loaded checkpoint's lists).
    std::span<const std::uint32_t> force_neighbours(std::size_t i) const {
        if (i >= m_fn_thread.size() || m_fn_thread[i] >= m_fn.size()) return {};
        return {m_fn[m_fn_thread[i]].data() + m_fn_begin[i], m_fn_count[i]};
    }
    /// Checkpoints: the force neighbours of the particles of the last walk (a new block's
    /// limiter reads them before any loop).
    void save_force_neighbours(io::StateWriter &w) const {
        std::vector<std::uint32_t> count, flat;
        if (!m_fn.empty())
            for (const std::uint32_t i : m_walk) {
                const auto list = force_neighbours(i);
                count.push_back(std::uint32_t(list.size()));
                flat.insert(flat.end(), list.begin(), list.end());
            }
        else
            count.assign(m_walk.size(), 0);
        w.array("sph.walk", m_walk);
        w.array("sph.force_neighbour_count", count);
        w.array("sph.force_neighbours", flat);
    }
    void load_force_neighbours(io::StateReader &r, std::size_t n) {
        std::vector<std::uint32_t> count;
        r.array_into("sph.walk", m_walk);
        r.array_into("sph.force_neighbour_count", count, m_walk.size());
        m_fn.assign(std::size_t(std::max(1, omp_get_max_threads())), IndexList{});
        r.array_into("sph.force_neighbours", static_cast<std::vector<std::uint32_t> &>(m_fn[0]));
        m_fn_thread.assign(n, 0);
        m_fn_begin.assign(n, 0);
        m_fn_count.assign(n, 0);
        std::size_t begin = 0;
        for (std::size_t k = 0; k < m_walk.size(); ++k) {
            const std::uint32_t i = m_walk[k];
            if (i >= n) throw InputError("sph: the checkpoint's walk names a particle beyond n");
            m_fn_begin[i] = begin;
            m_fn_count[i] = count[k];
            begin += count[k];
        }
        if (begin != m_fn[0].size())
            throw InputError("sph: the checkpoint's force neighbours do not match their counts");
    }

    /// Radius within which particle i's kept candidates are complete.
    Real kept_radius(std::size_t i) const { return m_radius[i]; }
    /// Particle i's kept candidates (its Verlet list or the copy).
    const std::uint32_t *kept_list(std::size_t i) const {
        const std::uint32_t src = m_owner[i];
        return (src >= from_verlet ? m_vl[src - from_verlet].data() : m_kept[src].data()) +
               m_begin[i];
    }
    std::size_t kept_count(std::size_t i) const { return m_count[i]; }

    /// The order in which the pair loops visit the n real particles: cell by cell, the cells in
    /// columns of walk_tile x walk_tile cells across axes 0 and 1, each column swept along axis
    /// 2.  A row-major sweep touches three planes of cells at a time, a column (walk_tile + 2)^2
    /// x 3 cells; the storage stays row-major, so the cell list's runs of cells along axis 0
    /// stay contiguous.  Each particle's sums do not depend on the order.
    void build_walk(std::size_t n) {
        std::array<std::size_t, 3> nc{1, 1, 1};
        const auto per_axis = grid.cells_per_axis();
        for (int a = 0; a < D; ++a) nc[std::size_t(a)] = per_axis[std::size_t(a)];
        m_walk.clear();
        m_walk.reserve(n);
        for (std::size_t ty = 0; ty < nc[1]; ty += walk_tile)
            for (std::size_t tx = 0; tx < nc[0]; tx += walk_tile)
                for (std::size_t iz = 0; iz < nc[2]; ++iz)
                    for (std::size_t iy = ty; iy < std::min(ty + walk_tile, nc[1]); ++iy)
                        for (std::size_t ix = tx; ix < std::min(tx + walk_tile, nc[0]); ++ix)
                            for (std::size_t j :
                                 grid.cell_particles((iz * nc[1] + iy) * nc[0] + ix))
                                if (j < n && (computed.empty() || computed[j] != 0))
                                    m_walk.push_back(std::uint32_t(j));
        PARTICULA_ASSERT(!computed.empty() || m_walk.size() == n);
    }
    const std::uint32_t *walk() const { return m_walk.data(); }
    std::size_t walk_size() const { return m_walk.size(); }
    /// Keeps in the walk only the particles with active[i] set (individual time steps), in the
    /// same order; the others go to rest().
    void restrict_walk(std::span<const std::uint8_t> active) {
        m_rest.clear();
        for (std::uint32_t i : m_walk)
            if (active[i] == 0) m_rest.push_back(i);
        std::erase_if(m_walk, [&](std::uint32_t i) { return active[i] == 0; });
    }
    /// The real particles left out of the walk by restrict_walk.
    std::span<const std::uint32_t> rest() const { return m_rest; }

    /// Particles per piece of work in the pair loops: large pieces, so that each thread sweeps
    /// a region of its own, but at least 16 per thread for the balance.
    static int pair_chunk(std::size_t n) {
        const auto threads = std::size_t(std::max(1, omp_get_max_threads()));
        return int(std::clamp<std::size_t>(n / (16 * threads), 64, 1024));
    }

    /// Puts the particles with h above h_big into the coarse grid of cells `cell` wide;
    /// false if there are none.
    bool build_big_grid(std::span<const Vec<D>> x, std::span<const Real> h, Real h_big,
                        const Box<D> &box, Real cell) {
        big_index.clear();
        m_x_big.clear();
        for (std::size_t j = 0; j < x.size(); ++j)
            if (h[j] > h_big) {
                big_index.push_back(j);
                m_x_big.push_back(x[j]);
            }
        if (big_index.empty()) return false;
        big_grid.build(std::span<const Vec<D>>(m_x_big.data(), m_x_big.size()), box, cell);
        return true;
    }

private:
    /// The longest path of the particles in each cell of the grid.
    void cell_paths(std::size_t n, const Box<D> &box) {
        for (int a = 0; a < D; ++a) m_periodic[std::size_t(a)] = box.periodic[std::size_t(a)];
        m_cell_path.assign(grid.cell_count(), 0);
        for (std::size_t c = 0; c < m_cell_path.size(); ++c)
            for (std::size_t j : grid.cell_particles(c))
                if (j < n) m_cell_path[c] = std::max(m_cell_path[c], m_path[j]);
    }
    /// Entries in the Verlet lists' storage.
    std::size_t stored() const {
        std::size_t total = 0;
        for (const auto &list : m_vl) total += list.size();
        return total;
    }

    std::vector<Vec<D>> m_x_big; ///< positions of the big_index particles
    std::vector<std::uint32_t> m_walk, m_rest;
    std::vector<Candidates<D>> m_scratch;
    // Candidate lists of the last density loop: per thread, and per particle where it lies.
    std::vector<IndexList> m_kept;
    std::vector<std::uint32_t> m_owner, m_count;
    std::vector<std::size_t> m_begin;
    std::vector<Real> m_radius;
    // Force neighbours (individual steps).
    std::vector<IndexList> m_fn;
    std::vector<std::uint32_t> m_fn_thread, m_fn_count;
    std::vector<std::size_t> m_fn_begin;
    // Verlet lists over several steps.
    std::vector<IndexList> m_vl;
    std::vector<std::uint32_t> m_vl_thread, m_vl_count;
    std::vector<std::size_t> m_vl_begin;
    std::vector<Real> m_vl_radius;
    std::vector<Real> m_path;      ///< each particle's path since the last full rebuild
    std::vector<Real> m_vl_path;   ///< m_path of each particle when its list was built
    std::vector<Real> m_cell_path; ///< the longest m_path in each cell of the grid
    std::array<bool, 3> m_periodic{false, false, false};
    std::vector<Vec<D>> m_x_ref;
    std::vector<Vec<D>> m_x_last; ///< positions at the last plan_verlet
    std::size_t m_built = 0;      ///< storage after the last full rebuild
    Real m_skin = 0;
    bool m_verlet_valid = false;
    bool m_lazy = false; ///< lists rebuilt one by one since the last full rebuild
};

} // namespace particula::sph::engine
