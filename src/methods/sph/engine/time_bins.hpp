#pragma once
// Individual (hierarchical) time steps, as in Gadget-2 (Springel 2005, "The cosmological
// simulation code GADGET-2", MNRAS 364, 1105) and SWIFT: a block of length T is cut into 2^K
// ticks; particle i steps T / 2^b_i on its bin b_i, the largest step within its own criterion.
// Each step is a kick-drift-kick leapfrog of its own length: the opening half kick when the
// step starts, the closing one with the forces at its end.  Between its kicks a particle is
// inactive: it is only drifted (positions with the half-step velocity, the predicted velocity
// and energy, h and rho extrapolated with div v), so that its active neighbours see it where
// it is.  The time-step limiter (Saitoh & Makino 2009, ApJ 697, L99; Durier & Dalla Vecchia
// 2012, MNRAS 419, 465) keeps every particle's step within a factor of its neighbours' and
// wakes an inactive particle whose neighbour has a much shorter step: its step is cut to end
// at the next tick of the bin allowed, with its opening kick and drift redone for the shorter
// step.  The columns of the state are in Particles (bin, tick_begin, tick_length, active).
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <span>
#include <vector>

#include "engine/boundaries.hpp"
#include "engine/common.hpp"
#include "engine/particles.hpp"
#include "engine/time_step.hpp"
#include "particula/io/state.hpp"
#include "particula/methods/sph/settings.hpp"

namespace particula::sph::engine {

template <int D>
class TimeBins {
public:
    explicit TimeBins(const Settings &set)
        : m_set(set), m_top(std::max(set.time_bins, 1) - 1),
          m_spread(set.limiter > 0 ? std::countr_zero(unsigned(set.limiter)) : -1) {}

    /// The block's clock, for a checkpoint (the bins themselves are particle columns).
    void save_state(io::StateWriter &w) const {
        w.value("sph.bins.clock", std::array<Real, 4>{m_t0, m_t_stop, m_length, m_tick});
        w.value("sph.bins.now", m_now);
    }
    void load_state(io::StateReader &r) {
        const auto clock = r.value<std::array<Real, 4>>("sph.bins.clock");
        m_t0 = clock[0];
        m_t_stop = clock[1];
        m_length = clock[2];
        m_tick = clock[3];
        m_now = r.value<std::int64_t>("sph.bins.now");
    }

    /// Whether a block is under way (some particle's step ends before the block does).
    bool open() const { return m_now < ticks(); }
    Real length() const { return m_length; }
    std::int64_t now() const { return m_now; }
    std::int64_t ticks() const { return std::int64_t(1) << m_top; }
    /// The time of the current tick: the block's end lands exactly on it (t_stop if reached).
    Real time() const { return m_now < ticks() ? m_t0 + Real(m_now) * m_tick : end(); }
    /// The time at which the block ends.
    Real end() const { return m_t0 + m_length >= m_t_stop ? m_t_stop : m_t0 + m_length; }
    /// Particle i's step.
    Real step_of(const Particles<D> &p, std::size_t i) const {
        return Real(p.tick_length[i]) * m_tick;
    }

    /// Starts a block at t with every particle synchronised (its forces of now): the block is
    /// the smallest criterion times a power of two (at most 2^K) within the largest, capped by
    /// dt_max and landing on t_stop as a global step does; bins from the criteria and the
    /// limiter, opening kicks.
    /// neighbours(i, f) calls f(j) for the real particles near i.
    template <class Neighbours>
    void start(Particles<D> &p, std::size_t n, Real t, Real t_stop, bool evolve_e,
               Neighbours &&neighbours) {
        Real lo = std::numeric_limits<Real>::infinity(), hi = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const Real dt = criterion(p, i);
            lo = std::min(lo, dt);
            hi = std::max(hi, dt);
        }
        // The smallest criterion times the largest power of two within the largest, so that
        // the particle of the smallest steps it exactly (no particle steps shorter than the
        // global step would).
        int levels = 0;
        while (levels < m_top && std::ldexp(lo, levels + 1) <= hi) ++levels;
        const Real block = std::min(std::ldexp(lo, levels), m_set.dt_max);
        m_length = step_length(t, t_stop, block, m_set.dt_max);
        m_t0 = t;
        m_t_stop = t_stop;
        m_tick = std::ldexp(m_length, -m_top);
        m_now = 0;
        p.bin.resize(n);
        p.tick_begin.assign(n, 0);
        p.tick_length.resize(n);
        p.active.assign(n, 1);
        m_active.resize(n);
        std::iota(m_active.begin(), m_active.end(), std::uint32_t(0));
        p.v_half.resize(n);
        p.e_half.resize(n);
        m_want.resize(n);
        for (std::size_t i = 0; i < n; ++i) m_want[i] = bin_of(criterion(p, i));
        settle(p, neighbours);
        for (std::size_t i = 0; i < n; ++i) begin_step(p, i, m_want[i], evolve_e);
    }

    /// Moves to the next tick at which a step ends; returns the time drifted.
    Real advance(const Particles<D> &p, std::size_t n) {
        std::int64_t next = ticks();
        for (std::size_t i = 0; i < n; ++i)
            next = std::min(next, p.tick_begin[i] + p.tick_length[i]);
        const Real dt = Real(next - m_now) * m_tick;
        m_now = next;
        return dt;
    }

    /// Marks the particles whose step ends now (the column `active` and the list active());
    /// returns how many.
    std::size_t mark_active(Particles<D> &p, std::size_t n) {
        m_active.clear();
        for (std::size_t i = 0; i < n; ++i) {
            p.active[i] = p.tick_begin[i] + p.tick_length[i] == m_now ? 1 : 0;
            if (p.active[i] != 0) m_active.push_back(std::uint32_t(i));
        }
        return m_active.size();
    }
    /// The list of active particles again from the column (after the particles were reordered).
    void relist(const Particles<D> &p, std::size_t n) {
        m_active.clear();
        for (std::size_t i = 0; i < n; ++i)
            if (p.active[i] != 0) m_active.push_back(std::uint32_t(i));
    }
    /// The particles marked by the last mark_active (or start), in index order.
    std::span<const std::uint32_t> active() const { return m_active; }

    /// Drifts every particle by dt to now: x with the half-step velocity, the predicted v and
    /// e of its own step, h and rho with div v.
    void drift(Particles<D> &p, std::size_t n, Real dt, bool evolve_e,
               const Boundaries<D> &boundaries) const {
        const bool predict = p.divv.size() == n;
        const auto count = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) num_threads(light_loop_threads(n))
        for (std::ptrdiff_t ii = 0; ii < count; ++ii) {
            const auto i = std::size_t(ii);
            p.x[i] += dt * p.v_half[i];
            if (predict) {
                p.h[i] *= std::exp(dt * p.divv[i] / Real(D));
                p.rho[i] *= std::exp(-dt * p.divv[i]);
            }
            predict_at_now(p, i, evolve_e);
            boundaries.reflect(p.x[i], p.v[i], p.v_half[i]);
        }
    }

    /// The closing half kick of the active particles with their new forces.
    void finish_steps(Particles<D> &p, bool evolve_e) const {
        for (const std::size_t i : m_active) {
            const Real half = Real(0.5) * step_of(p, i);
            p.v[i] = p.v_half[i] + half * p.a[i];
            if (evolve_e) p.e[i] = p.e_half[i] + half * p.de[i];
        }
    }

    /// Inside a block, after finish_steps: the next steps of the active particles (their
    /// criteria, on bins aligned with now, within the limiter), and the inactive neighbours
    /// the limiter wakes.  Returns how many were woken.
    template <class Neighbours>
    std::size_t restart_active(Particles<D> &p, std::size_t n, bool evolve_e,
                               const Boundaries<D> &boundaries, Neighbours &&neighbours) {
        // A step starting now must divide now: bins below `aligned` would cross their tick.
        const int aligned = m_top - std::countr_zero(std::uint64_t(m_now));
        m_want.resize(n);
        for (const std::size_t i : m_active) m_want[i] = std::max(bin_of(criterion(p, i)), aligned);
        settle(p, neighbours);
        for (const std::size_t i : m_active) begin_step(p, i, m_want[i], evolve_e);
        return wake(p, n, evolve_e, boundaries, neighbours);
    }

    /// Particles per bin (none before the first block); empty with a global step.
    std::vector<std::size_t> histogram(const Particles<D> &p, std::size_t n) const {
        if (m_set.time_steps != TimeSteps::individual) return {};
        std::vector<std::size_t> counts(std::size_t(m_top) + 1, 0);
        for (std::size_t i = 0; i < std::min(n, p.bin.size()); ++i) ++counts[std::size_t(p.bin[i])];
        return counts;
    }

private:
    Real criterion(const Particles<D> &p, std::size_t i) const {
        return particle_time_step<D>(m_set, p.h[i], p.vsig[i], p.a[i]);
    }

    /// The limiter's spread between particle i and its neighbour j: none where j's pressure
    /// is more than sph.limiter_jump times i's (a shock reaching i: i steps with j, so that
    /// the rise of its forces and heating is not taken in a step twice as long).
    int spread(const Particles<D> &p, std::size_t i, std::size_t j) const {
        return m_set.limiter_jump > 0 && p.p[j] > m_set.limiter_jump * p.p[i] ? 0 : m_spread;
    }

    /// The smallest bin whose step is within dt (the last bin if none is).
    int bin_of(Real dt) const {
        int b = 0;
        while (b < m_top && std::ldexp(m_length, -b) > dt) ++b;
        return b;
    }

    /// Starts particle i's step on bin b now: the opening half kick.
    void begin_step(Particles<D> &p, std::size_t i, int b, bool evolve_e) const {
        p.bin[i] = b;
        p.tick_begin[i] = m_now;
        p.tick_length[i] = std::int64_t(1) << (m_top - b);
        const Real half = Real(0.5) * step_of(p, i);
        p.v_half[i] = p.v[i] + half * p.a[i];
        p.e_half[i] = evolve_e ? p.e[i] + half * p.de[i] : p.e[i];
    }

    /// v and e of particle i at now from its half-step values (the end of its step when now
    /// is), e kept non-negative.
    void predict_at_now(Particles<D> &p, std::size_t i, bool evolve_e) const {
        const std::int64_t ticks_in = 2 * (m_now - p.tick_begin[i]) - p.tick_length[i];
        const Real since_mid = Real(ticks_in) * (Real(0.5) * m_tick);
        p.v[i] = p.v_half[i] + since_mid * p.a[i];
        if (evolve_e) p.e[i] = std::max(p.e_half[i] + since_mid * p.de[i], Real(0));
    }

    /// The limiter on the active particles' wanted bins (m_want), to its fixed point: each
    /// pass spreads a short step one neighbour further; the bins of the active particles are
    /// then the wanted ones.
    template <class Neighbours>
    void settle(Particles<D> &p, Neighbours &&neighbours) {
        for (int pass = 0; pass <= m_top + 1; ++pass) {
            for (const std::size_t i : m_active) p.bin[i] = m_want[i];
            if (!limit(p, neighbours)) break;
        }
    }

    /// One pass of the limiter: each active particle's wanted bin at least a neighbour's bin
    /// (in p.bin, so that the order of the particles does not matter) less the spread.
    /// Returns whether a bin was raised.
    template <class Neighbours>
    bool limit(const Particles<D> &p, Neighbours &&neighbours) {
        if (m_spread < 0) return false;
        bool raised = false;
        for (const std::size_t i : m_active) {
            int b = m_want[i];
            neighbours(i, [&](std::size_t j) { b = std::max(b, p.bin[j] - spread(p, i, j)); });
            raised = raised || b > m_want[i];
            m_want[i] = b;
        }
        return raised;
    }

    /// Inactive particles beside an active one whose step is more than the limiter's factor
    /// shorter: their step is cut to end at the next tick of the bin allowed.
    template <class Neighbours>
    std::size_t wake(Particles<D> &p, std::size_t n, bool evolve_e, const Boundaries<D> &boundaries,
                     Neighbours &&neighbours) {
        if (m_spread < 0) return 0;
        // m_raise is -1 except at the particles in m_raised, which are reset after use.
        m_raise.resize(n, -1);
        m_raised.clear();
        for (const std::size_t i : m_active) {
            neighbours(i, [&](std::size_t j) {
                const int b = p.bin[i] - spread(p, j, i);
                if (p.active[j] || p.bin[j] >= b) return;
                if (m_raise[j] < 0) m_raised.push_back(std::uint32_t(j));
                m_raise[j] = std::max(m_raise[j], b);
            });
        }
        std::size_t woken = 0;
        for (const std::size_t j : m_raised) {
            woken += shorten(p, j, m_raise[j], evolve_e, boundaries);
            m_raise[j] = -1;
        }
        return woken;
    }

    /// Cuts inactive particle j's step to end at the first tick after now on bin b, as if it
    /// had been started with that length: the opening kick and the drift since are corrected.
    bool shorten(Particles<D> &p, std::size_t j, int b, bool evolve_e,
                 const Boundaries<D> &boundaries) const {
        const std::int64_t step = std::int64_t(1) << (m_top - b);
        const std::int64_t end = (m_now / step + 1) * step;
        const std::int64_t old_end = p.tick_begin[j] + p.tick_length[j];
        if (end >= old_end) return false; // its step ends in time
        p.bin[j] = b;
        const std::int64_t length = end - p.tick_begin[j];
        const Real change = Real(0.5) * Real(length - p.tick_length[j]) * m_tick;
        const Real elapsed = Real(m_now - p.tick_begin[j]) * m_tick;
        const Vec<D> dv = change * p.a[j];
        p.x[j] += elapsed * dv;
        p.v_half[j] += dv;
        if (evolve_e) p.e_half[j] += change * p.de[j];
        p.tick_length[j] = length;
        predict_at_now(p, j, evolve_e);
        boundaries.reflect(p.x[j], p.v[j], p.v_half[j]);
        return true;
    }

    const Settings &m_set;
    int m_top = 0;    ///< K: the block has 2^K ticks, bins 0 .. K
    int m_spread = 0; ///< log2 of the limiter's factor; -1 without the limiter
    Real m_t0 = 0, m_t_stop = 0, m_length = 0, m_tick = 0;
    std::int64_t m_now = std::int64_t(1) << m_top; ///< the tick reached; no block yet
    std::vector<int> m_want, m_raise;
    std::vector<std::uint32_t> m_active, m_raised;
};

} // namespace particula::sph::engine
