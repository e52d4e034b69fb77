#pragma once
// The exactly conservative particle method for 1D scalar conservation laws u_t + f(u)_x = 0 of
// Y. Farjoun and B. Seibold, An exactly conservative particle method for one dimensional scalar
// conservation laws, J. Comput. Phys. 228 (2009) 5298-5315 (arXiv:0809.0726).
//
// Particles (x_i, u_i) move exactly on characteristics, x_i(t) = X_i + f'(u_i) t.  Between
// neighbours the solution is the similarity interpolant (f'(u) linear in x), whose area is
// (x2 - x1) a(u1, u2).  Time stepping is event driven: every neighbour pair has one event, a
// collision (f'(u_i) > f'(u_j)) or the moment its gap reaches d_max (f'(u_i) < f'(u_j)); the events
// sit in a priority queue and only the pairs around an event are rescheduled, so a run costs
// O(N log N).  Three shock treatments:
//  - merge (the 2009 paper): colliding particles are replaced by one particle whose value keeps
//    the area over its two neighbours (eq. 16), marked as a shock particle; before output the
//    shock is located by conserving the area over [x1, x3] with constant states (Sect. 5).
//  - envelope (formerly track): colliding particles pass each other and the chain becomes
//    multivalued; the shocks are the points where the Lax-Oleinik functional G(x) = int u dx
//    along the chain (exactly the cumulative signed area) is crossed by a later branch, so each
//    shock carries the left and right states of the neighbouring interpolants, moves with the
//    Rankine-Hugoniot speed, hides (absorbs) the particles it overtakes, and shocks that meet
//    become one.  Convex or concave flux, or monotone data across one inflection point (all
//    jumps one way: the lower envelope for decreasing data, the upper for increasing).
//  - shock_particles: colliding particles become one shock particle carrying a left and a
//    right state; it moves so that the area between its neighbours is exact (equivalently at
//    the Rankine-Hugoniot speed of its states), absorbs the particles that reach it, merges with
//    a shock particle it meets, and turns ordinary when its jump vanishes (particle_solver_
//    shock_particles.cpp).  Across an inflection point its states satisfy Oleinik's condition,
//    tangent on a centred fan behind it (the Welge point of Buckley-Leverett); a shock that
//    runs past characteristics it absorbed sheds them again (particle_solver_tangency.cpp).
// A flux with one inflection point u* on the data range (Buckley-Leverett; Sect. 6 of the
// paper) is handled by inflection particles: a particle carrying u* sits between any two
// neighbours on different sides of u*, so f is convex or concave on every interval; implemented
// for f'''(u*) < 0, where the inflection particle is the fastest.  merge tracks a collision in
// which an inflection particle or a shock particle takes part (or is next to it) with a shock
// particle, which keeps the fan behind an Oleinik shock exactly where a merged value with
// constant states cannot; elsewhere it merges.  All conserve the total (signed) area to
// round-off.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <queue>
#include <vector>

#include "particula/core/types.hpp"
#include "particula/flux/flux.hpp"
#include "particula/io/state.hpp"

namespace particula::conservation_law {

enum class ShockTreatment { merge, envelope, shock_particles };
enum class Boundary { periodic, outflow, inflow };

struct SolverSettings {
    flux::Flux flux;
    Real lo = 0;
    Real hi = 1;
    Boundary left = Boundary::periodic;
    Boundary right = Boundary::periodic;
    Real left_value = 0;  ///< inflow value at lo
    Real right_value = 0; ///< inflow value at hi
    Real d_max = 0;       ///< a spreading gap is split when it reaches d_max (> 0)
    ShockTreatment shocks = ShockTreatment::merge;
    /// Balance law u_t + f(u)_x = g(x, u) (Sect. 7): the characteristic ODE x' = f'(u),
    /// u' = g(x, u) is integrated by RK4 with the fixed step dt, pairs closer than d_min are
    /// merged and gaps wider than d_max split after every step.  Empty: no source, exact events.
    std::function<Real(Real, Real)> source;
    Real dt = 0;
    Real d_min = 0;
};

/// A point of a piecewise solution: consecutive nodes with x1 < x2 bound a similarity
/// interpolant, equal x a jump.
struct Node {
    Real x;
    Real u;
};

struct SolverCounters {
    std::size_t events = 0;
    std::size_t merges = 0;
    std::size_t insertions = 0;
    std::size_t removals = 0;
    std::size_t out_of_range = 0; ///< merged values outside [u2, u3] (Lemma 3)
    std::size_t shed = 0;         ///< ghosts that came back through their shock (tangency)
    std::size_t vanished = 0;     ///< shock particles whose jump vanished (ordinary again)
};

class ParticleSolver {
public:
    /// `x` sorted (equal neighbours make a jump), inside [lo, hi] (periodic: [lo, hi)).
    /// Throws InputError for bad settings or data.
    ParticleSolver(SolverSettings settings, const std::vector<Real> &x, const std::vector<Real> &u);

    Real time() const { return m_t; }
    std::size_t size() const { return m_count; }

    /// Process the next event (and those at the same instant) or stop at t_stop, whichever comes
    /// first; returns the time advanced.
    Real advance(Real t_stop);

    struct Particles {
        std::vector<Real> x; ///< periodic: wrapped into [lo, hi)
        std::vector<Real> u;
        std::vector<Real> shock; ///< 1 for merged (merge), overtaken (envelope) or shock particles
        ///< (shock_particles: u is the mean of the two states)
        std::vector<ParticleId> id;
    };
    /// The particles in chain order.
    Particles particles() const;

    /// The single-valued solution on [lo, hi] with shocks located (merge: area-conserving
    /// post-processing; track: the Lax-Oleinik envelope).
    std::vector<Node> reconstruction() const;

    /// Sum of (x_{i+1} - x_i) a(u_i, u_{i+1}) over the chain (one period when periodic).
    Real chain_area() const;
    /// chain_area plus the area removed at outflow boundaries, minus the area brought in at
    /// inflow boundaries and minus the exact change int [u f' - f] dt of the area between the end
    /// particles (eq. 8 of the paper): constant up to round-off.
    Real conserved_area() const {
        return chain_area() + m_removed_area - m_added_area - m_end_flux;
    }
    Real total_variation() const;

    const SolverCounters &counters() const { return m_counters; }

    /// Checkpoints (particle_solver_state.cpp): the chain with its free slots, the shock
    /// particles and their cached positions, the event queue as it lies in memory (so that
    /// events of equal time leave it in the same order), the balances and the counters.
    void save_state(io::StateWriter &w) const;
    void load_state(io::StateReader &r);
    const SolverSettings &settings() const { return m_settings; }

private:
    // The implementation is spread over one file per job, named in each group below.  Where
    // the shock treatments differ there is exactly one place, particle_solver_shocks.cpp: a
    // further treatment adds an enumerator to ShockTreatment, a case to each of the four
    // functions there, and its own file with what it does at a collision and on output.

    static constexpr std::size_t none = static_cast<std::size_t>(-1);
    enum class EventKind : int { insert = 0, collision = 1, inflow_left = 2, inflow_right = 3 };
    struct Event {
        Real time;
        EventKind kind;
        std::size_t i, j;
        std::uint64_t vi, vj;
    };
    struct Later {
        bool operator()(const Event &a, const Event &b) const {
            return a.time > b.time || (a.time == b.time && int(a.kind) > int(b.kind));
        }
    };

    bool periodic() const { return m_settings.left == Boundary::periodic; }
    Real period() const { return m_settings.hi - m_settings.lo; }
    Real pos(std::size_t i) const { return is_shock(i) ? shock_x(i) : m_X[i] + m_c[i] * m_t; }
    bool wraps(std::size_t i) const { return periodic() && m_next[i] == m_head; }
    /// Position of next(i) (prev(i)) in the frame of i.
    Real pos_next(std::size_t i) const { return pos(m_next[i]) + (wraps(i) ? period() : 0); }
    Real pos_prev(std::size_t i) const {
        return pos(m_prev[i]) - (periodic() && i == m_head ? period() : 0);
    }
    bool has_next(std::size_t i) const { return m_next[i] != none; }
    bool has_prev(std::size_t i) const { return m_prev[i] != none; }
    bool is_inflection(std::size_t i) const { return m_has_inflection && m_u[i] == m_ustar; }

    // Shock particles (particle_solver_shock_particles.cpp).  A shock particle S keeps the
    // characteristics of the last particles it absorbed on either side (its ghosts, beyond the
    // shock); left of S the solution is the interpolant between the left end (the left
    // neighbour, or its right ghost if that is a shock) and the left ghost, and alike on the
    // right.  Its position x solves W(x) = w0 + rate (t - t0), W(x) the area of the left
    // interpolant over [x, ghost] plus that of the right one over [ghost, x]: the area between
    // its neighbours is then exact (rate = F(left ghost) - F(right ghost), F = u f' - f).
    struct Characteristic {
        Real X = 0, u = 0, c = 0;
        Real at(Real t) const { return X + c * t; }
    };
    struct ShockParticle {
        Characteristic left, right;
        /// The ghosts before the current ones, last absorbed last: a ghost that comes back
        /// through the shock (tangency) hands its place back to the one before it.
        std::vector<Characteristic> absorbed_left, absorbed_right;
        Real w0 = 0, t0 = 0, rate = 0;
        Real target(Real t) const { return w0 + rate * (t - t0); }
    };
    bool is_shock(std::size_t i) const { return m_kind[i] != 0; }
    Characteristic characteristic(std::size_t i) const { return {m_X[i], m_u[i], m_c[i]}; }
    /// The ends of S's interpolants, in S's frame (a shock neighbour lends its ghost).
    Characteristic left_end(std::size_t i) const;
    Characteristic right_end(std::size_t i) const;
    /// W(now) = w and W's rate from the ghosts s.left, s.right (after a change of ghosts).
    void restart_shock(ShockParticle &s, Real w) const;
    /// A shock particle in a checkpoint without its absorbed ghosts, which follow it.
    struct ShockFixed {
        Characteristic left, right;
        Real w0, t0, rate;
        std::size_t absorbed_left, absorbed_right;
    };
    /// The shock particles in a checkpoint, with their absorbed ghosts (particle_solver_state.cpp).
    void save_shocks(io::StateWriter &w) const;
    void load_shocks(io::StateReader &r);
    Real shock_area(std::size_t i, Real x, Real t) const; ///< W(x) at time t
    Real shock_position(std::size_t i, Real t) const;
    /// +1 where the state left of S at x exceeds the right one (W decreases), else -1.
    Real jump_sign(std::size_t i, Real x, Real t) const;
    // Tangency (particle_solver_tangency.cpp): a ghost that comes back through its shock.
    /// -1 (+1) when the left (right) ghost of shock particle i has come back through it at t,
    /// 0 otherwise.
    int emerged_side(std::size_t i, Real t) const;
    /// The ghost that came back through shock particle i becomes an ordinary particle again,
    /// and the characteristic absorbed before it the ghost.
    void shed(std::size_t i);
    Real shock_x(std::size_t i) const; ///< at the current time, cached
    Real pos_at(std::size_t i, Real t) const {
        return is_shock(i) ? shock_position(i, t) : m_X[i] + m_c[i] * t;
    }
    Real u_left(std::size_t i) const;  ///< the state left of i (its value if ordinary)
    Real u_right(std::size_t i) const; ///< the state right of i
    void schedule_shock_pair(std::size_t i);
    void shock_collide(std::size_t i);
    void shock_split(std::size_t i);
    void create_shock(std::size_t i);
    void absorb(std::size_t i); ///< the pair (i, next(i)) with one ordinary particle
    void merge_shocks(std::size_t i);
    void settle_shock(std::size_t i); ///< reschedule around i; ordinary again if no jump left

    // Setup (particle_solver.cpp): the flux on the data range, inflection particles, the chain.
    flux::Curvature add_inflection_particles(std::vector<Real> &xs, std::vector<Real> &us,
                                             Real umin, Real umax);
    void link(const std::vector<Real> &xs, const std::vector<Real> &us);

    // Storage and links (particle_solver_chain.cpp).
    std::size_t new_slot();
    void set_state(std::size_t i, Real x, Real u);
    void touch(std::size_t i) {
        ++m_version[i];
        ++m_epoch;
    }
    void erase(std::size_t i);
    std::size_t insert_after(std::size_t i, Real x, Real u);
    std::size_t insert_first(Real x, Real u); ///< a new head
    /// Particle indices along the chain from the head (once round a periodic ring).
    std::vector<std::size_t> chain_order() const;
    /// Chain nodes in order; periodic: three periods around [lo, hi), with the ring's shock flags.
    void chain(std::vector<Node> &nodes, std::vector<char> &flags) const;

    // The event queue (particle_solver_events.cpp).
    void schedule_pair(std::size_t i);
    void schedule_inflow();
    bool valid(const Event &e) const;
    void move_to(Real t);
    void process(const Event &e);

    // Where the shock treatments differ (particle_solver_shocks.cpp).
    /// f'(u_i) > f'(u_j) for the neighbours i, j = next(i), `gap0` apart at t = 0.
    void schedule_collision(std::size_t i, std::size_t j, Real gap0);
    /// A scheduled collision of i and next(i) has come.
    void collide(std::size_t i);
    /// merge across an inflection point: the collision of i and next(i) makes or meets a shock
    /// particle (an inflection particle or a shock particle takes part or is next to them).
    bool tracked_collision(std::size_t i) const;
    /// The single-valued solution with the shocks located, before clipping to [lo, hi].
    std::vector<Node> located_solution() const;
    /// The ShockFlags of the particles in `order`.
    std::vector<Real> shock_flags(const std::vector<std::size_t> &order) const;

    // Merging (particle_solver_merge.cpp) and the merge treatment's shock location
    // (particle_solver_reconstruction.cpp).
    void merge(std::size_t i);
    Real solve_merge(Real xp, Real up, bool with_p, Real xm, Real xq, Real uq, bool with_q,
                     Real area, Real ui, Real uj) const;
    std::vector<Node> merge_reconstruction() const;

    // The track treatment (particle_solver_envelope.cpp): the Lax-Oleinik envelope and the
    // particles it hides.
    std::vector<Node> track_reconstruction() const;
    std::vector<Real> hidden_flags(const std::vector<std::size_t> &order) const;

    // Insertion (particle_solver_insertion.cpp): in spreading gaps, at inflow boundaries, and
    // the removal of particles that left the domain.
    void split(std::size_t i); ///< insert a particle in the middle of the gap after i
    void inflow_left();
    void inflow_right();
    void prune_ends();
    /// Shock particle i, outside the domain, becomes the end particle with state u.
    void end_shock(std::size_t i, Real u);

    // Balance laws (particle_solver_source.cpp): fixed RK4 steps instead of events.
    Real source_step(Real t_stop);
    void manage_gaps();

    // Output (particle_solver_output.cpp; particles(), reconstruction() and area() too).
    std::vector<Node> clip(const std::vector<Node> &nodes) const;

    SolverSettings m_settings;
    Real m_t = 0;
    std::vector<Real> m_X, m_u, m_c;
    std::vector<std::size_t> m_next, m_prev;
    std::vector<std::uint64_t> m_version;
    std::vector<char> m_alive, m_shock;
    std::vector<char> m_kind; ///< 1 for a shock particle (shock_particles)
    std::vector<ShockParticle> m_sp;
    mutable std::vector<Real> m_sx, m_sx_t; ///< cached shock positions and their times
    mutable std::vector<std::uint64_t> m_sx_epoch;
    std::uint64_t m_epoch = 0; ///< changes with every change of the chain
    std::vector<ParticleId> m_id;
    std::vector<std::size_t> m_free;
    std::size_t m_head = none, m_tail = none, m_count = 0;
    ParticleId m_next_id = 1;
    Real m_removed_area = 0, m_added_area = 0, m_end_flux = 0;
    bool m_convex = true;
    bool m_has_inflection = false;
    Real m_ustar = 0;
    std::priority_queue<Event, std::vector<Event>, Later> m_queue;
    SolverCounters m_counters;
};

/// Area of a piecewise solution: sum of (x_{k+1} - x_k) a(u_k, u_{k+1}).
Real area(const flux::Flux &flux, const std::vector<Node> &nodes);

} // namespace particula::conservation_law
