#pragma once
// Lagrangian particles for the 1D shallow-water equations with moving-least-squares
// derivatives (the third method of MIT 18.336, lecture on particle methods):
//
//     x_j' = u_j,    h_j' = -h_j u_x(x_j),    u_j' = -g eta_x(x_j) + a_j,
//
// with eta = h + b the free surface, differentiated as a whole so that a lake at rest stays at
// rest (MLS reproduces constants), and a_j an artificial viscous force that acts only between
// neighbours that approach each other (von Neumann & Richtmyer, J. Appl. Phys. 21 (1950) 232,
// in the pairwise form of Lagrangian staggered hydrodynamics; see
// docs/methods/shallow_water.md).  u_x, eta_x and (h q)_x come from weighted quadratic MLS fits
// over the nearest particles (particula::mls).  Each particle carries a fixed mass m_j, so the
// total mass sum m_j is conserved to round-off; insertion into gaps and merging of close pairs
// redistribute mass and momentum exactly.  Wet/dry fronts: the fluid is where the particles are;
// a fit at a front uses the particles on its wet side only (a one-sided stencil), and h >= 0
// is enforced after every step.
#include <cstddef>
#include <functional>
#include <vector>

#include "particula/core/types.hpp"
#include "particula/integrators/runge_kutta.hpp"
#include "particula/io/state.hpp"
#include "particula/mls/fit.hpp"
#include "particula/mls/neighbours.hpp"

namespace particula::shallow_water {

enum class Boundary {
    periodic, ///< the domain [lo, hi) wraps around
    wall,     ///< reflecting walls at lo and hi (mirror ghost particles)
    open,     ///< no ghosts; particles that leave [lo, hi] are removed (outflow)
};

enum class NeighbourMode {
    nearest, ///< the stencil_count nearest particles
    radius,  ///< all particles within `radius`, widened to stencil_count where fewer
};

struct Options {
    Real gravity = 9.81;
    Real lo = 0, hi = 1;
    Boundary boundary = Boundary::wall;

    mls::FitOptions fit{2, mls::Weight::wendland(), 1e8};
    NeighbourMode neighbours = NeighbourMode::nearest;
    std::size_t stencil_count = 7; ///< neighbours of a fit, the particle itself included
    Real radius_factor = 1.5;      ///< support radius / farthest neighbour of the fit
    Real radius = 0;               ///< NeighbourMode::radius: the search radius (length)

    integrators::Scheme scheme = integrators::Scheme::rk4;
    Real cfl = 0.4; ///< dt = cfl * min_j spacing_j / (c_j + |u_j| + viscous speed_j)
    Real dt = 0;    ///< > 0: a fixed step instead of the CFL step

    bool viscosity = false;
    /// C_l in the pair pressure Q = h (C_q du^2 + C_l c |du|) for du = u_right - u_left < 0
    Real viscosity_linear = 0.5;
    Real viscosity_quadratic = 1.0; ///< C_q
    /// > 0: the dissipation of the acoustic Riemann solver between neighbouring particles, on
    /// the jumps of u and eta left by limited linear reconstructions with the MLS slopes, times
    /// this factor (1: the full acoustic dissipation)
    Real riemann_dissipation = 0;
    /// The dissipation's reconstruction also bounded by twice the outer neighbour difference.
    bool riemann_tvd = false;

    Real max_gap = 0; ///< > 0: insert a particle into every gap wider than this
    Real min_gap = 0; ///< > 0: merge the two particles of every gap narrower than this
};

/// Conserved and monitored totals.
struct Totals {
    Real mass = 0;     ///< sum m_j
    Real momentum = 0; ///< sum m_j u_j
    Real energy = 0;   ///< sum m_j (u_j^2/2 + g h_j/2 + g b(x_j))
};

class Solver {
public:
    /// Particles at positions x (any order) with depth h, velocity u and mass m; b is the
    /// bathymetry (flat if empty).  Throws InputError for inconsistent data.
    Solver(Options options, std::vector<Real> x, std::vector<Real> h, std::vector<Real> u,
           std::vector<Real> m, std::function<Real(Real)> bathymetry = {});

    const Options &options() const { return m_opt; }
    Real time() const { return m_t; }
    std::size_t steps() const { return m_steps; }
    std::size_t size() const { return m_x.size(); }
    const std::vector<Real> &x() const { return m_x; }
    const std::vector<Real> &h() const { return m_h; }
    const std::vector<Real> &u() const { return m_u; }
    const std::vector<Real> &m() const { return m_m; }
    const std::vector<ParticleId> &ids() const { return m_id; }
    Real bed(Real x) const { return m_bed ? m_bed(x) : 0; }

    /// The CFL step (or the fixed step) at the current state.
    Real stable_dt() const;
    /// One step of exactly dt, then particle management; returns dt.
    Real advance(Real dt);
    /// One step of min(stable_dt, t_stop - t), landing exactly on t_stop when it limits.
    Real step(Real t_stop);

    Totals totals() const;
    /// Mass that left through open boundaries.
    Real outflow_mass() const { return m_outflow; }
    std::size_t inserted() const { return m_inserted; }
    std::size_t merged() const { return m_merged; }

    /// Checkpoints (state.cpp): the particles, the time, the balances and the counters.
    void save_state(io::StateWriter &w) const;
    void load_state(io::StateReader &r);

    /// Voronoi length of each particle: (x_{j+1} - x_{j-1})/2 inside; at a wall the distance to
    /// the wall is added, at an open end or a front the half gap is mirrored outwards.
    std::vector<Real> voronoi_lengths() const;

    /// dy/dt for the state y = [x, h, u] (3N values); public for tests.
    void rhs(const std::vector<Real> &y, std::vector<Real> &dydt);

private:
    void build_extended(const std::vector<Real> &y); // particles plus ghosts, sorted
    /// Work arrays of one thread's fits.
    struct Workspace {
        mls::Fitter<1> fitter;
        mls::Stencil<1> stencil;
        std::vector<Vec<1>> off;
    };
    /// The fits take one thread per this many particles (one thread below it).
    static constexpr std::size_t parallel_threshold = 2048;
    void fit_window(Workspace &ws, const mls::Window &w, std::size_t p, std::size_t i,
                    const std::vector<Real> &y) const;
    void sort_particles();
    void apply_boundaries();
    void merge_close();
    void insert_into_gaps();
    void check_finite() const;
    void riemann_dissipation(const std::vector<Real> &y, std::vector<Real> &dydt) const;

    Options m_opt;
    std::vector<Real> m_x, m_h, m_u, m_m;
    std::vector<Real> m_ux, m_etax; // the MLS slopes of the last rhs, per particle
    std::vector<ParticleId> m_id;
    ParticleId m_next_id = 1;
    std::function<Real(Real)> m_bed;
    Real m_t = 0;
    std::size_t m_steps = 0;
    Real m_outflow = 0;
    std::size_t m_inserted = 0, m_merged = 0;

    integrators::RungeKutta<std::vector<Real>> m_rk;
    std::vector<Workspace> m_work; ///< one per thread
    std::vector<Real> m_y;

    // Work arrays of one right-hand side evaluation, kept to avoid allocation.
    std::vector<std::size_t> m_order;
    std::vector<Real> m_xw; ///< positions wrapped into the domain
    std::vector<Real> m_ex, m_eh, m_eu, m_eeta;
    std::vector<std::size_t> m_esrc; ///< particle each extended entry copies
    std::vector<std::size_t> m_epos; ///< extended index of each particle
    std::vector<char> m_edry;        ///< the dry ghost at a free end (h = 0)
};

struct InitialParticles {
    std::vector<Real> x, h, u, m;
};

/// n particles at the centres of n equal cells of [a, b], with m_j = h_j (b - a)/n (the
/// midpoint rule for the mass of each cell).
InitialParticles uniform_particles(Real a, Real b, std::size_t n,
                                   const std::function<Real(Real)> &depth,
                                   const std::function<Real(Real)> &velocity = {});

} // namespace particula::shallow_water
