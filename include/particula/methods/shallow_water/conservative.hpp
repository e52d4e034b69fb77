#pragma once
// Conservative Lagrangian particles for the 1D shallow-water equations
// (`shallow_water.scheme = "conservative"`).
//
// Each particle j carries a fixed volume of water V_j and owns the segment [X_j, X_{j+1}] of the
// line between its two interfaces: its depth is h_j = V_j / (X_{j+1} - X_j), so that
// int h dx = sum_j V_j holds to round-off at every step.  The interfaces move with the velocity
// u* of the Riemann problem between the neighbouring particles, and the momentum equation is
// written pairwise: the pressure p* of the same Riemann problem pushes the two particles of an
// interface apart with equal and opposite forces,
//
//     X_k' = u*_k,    V_j u_j' = p*_j - p*_{j+1} + bed force_j,
//
// so total momentum changes only by the wall pressures and the bed forces.  This is the
// Lagrangian form of Godunov's method (S. K. Godunov, Mat. Sb. 47 (1959) 271; for the shallow
// water equations in mass coordinates see E. F. Toro, Shock-Capturing Methods for Free-Surface
// Shallow Flows, Wiley 2001), here with second-order limited reconstruction of the surface and
// velocity (van Leer 1979) and SSP-RK2 in time (Shu & Osher 1988).  The Riemann solver is the
// Lagrangian two-shock approximation (impedances sqrt(g h_K h* (h_K + h*)/2), two fixed-point
// passes from the acoustic solution), which is exact across a single bore and dissipative only
// where the states differ.
//
// Bathymetry, well balanced: the particle's surface is eta_j = h_j + b(centre), the surface is
// reconstructed and the bed sampled at the interfaces, so the face depths are eta - b(X_k); the
// bed force is -g (h_- + h_+)/2 (b(X_{j+1}) - b(X_j)), the integral of -g h b_x for a linear
// depth.  A lake at rest (eta constant, u = 0) gives equal depths on both sides of every
// interface and forces that cancel to round-off over any bed.  Wet/dry: a free end of the water
// (a front) is an interface against dry bed, where p* = 0 and u* = u + 2 sqrt(g h) (the exact
// front speed of the Riemann problem with a dry side); depths stay positive because the cells
// cannot invert under the CFL step.
#include <cstddef>
#include <functional>
#include <vector>

#include "particula/core/types.hpp"
#include "particula/io/state.hpp"
#include "particula/methods/shallow_water/solver.hpp"

namespace particula::shallow_water {

/// shallow_water.scheme: the lecture's MLS particles (Solver) or the conservative ones.
enum class Scheme { mls, conservative };

enum class Limiter {
    none,     ///< first order (piecewise constant)
    minmod,   ///< minmod of the one-sided slopes
    mc,       ///< monotonised central (van Leer 1977)
    van_leer, ///< van Leer's harmonic mean
};

struct ConservativeOptions {
    Real gravity = 9.81;
    Real lo = 0, hi = 1;
    Boundary boundary = Boundary::wall;
    Limiter limiter = Limiter::mc;
    Real cfl = 0.8; ///< dt = cfl * min_j len_j / (c_j + compression speed_j)
    Real dt = 0;    ///< > 0: a fixed step instead of the CFL step
    /// > 1: split the particle at a front when its segment is longer than this many times its
    /// neighbour's (0: off).
    Real split_front = 1.5;
};

class ConservativeSolver {
public:
    /// Particles given by their interfaces X (n + 1 values, increasing), volumes V (n, > 0) and
    /// velocities u (n); b is the bathymetry (flat if empty).  An end of [X_0, X_n] that lies on
    /// the domain boundary takes the boundary's condition (wall, open; periodic needs both
    /// ends there), an end inside the domain is a free end (a wet/dry front).
    ConservativeSolver(ConservativeOptions options, std::vector<Real> X, std::vector<Real> V,
                       std::vector<Real> u, std::function<Real(Real)> bathymetry = {});

    const ConservativeOptions &options() const { return m_opt; }
    Real time() const { return m_t; }
    std::size_t steps() const { return m_steps; }
    std::size_t size() const { return m_V.size(); }
    const std::vector<Real> &interfaces() const { return m_X; }
    const std::vector<Real> &volumes() const { return m_V; }
    const std::vector<Real> &u() const { return m_u; }
    const std::vector<ParticleId> &ids() const { return m_id; }
    Real bed(Real x) const { return m_bed ? m_bed(x) : 0; }

    /// Centre of each particle's segment, its length, and its depth V_j / length.
    std::vector<Real> centres() const;
    std::vector<Real> lengths() const;
    std::vector<Real> depths() const;

    /// One SSP-RK2 step of min(CFL step, t_stop - t), landing exactly on t_stop when it limits.
    Real step(Real t_stop);

    /// mass = sum V_j, momentum = sum V_j u_j, energy = sum V_j (u^2/2 + g h/2 + g b(centre)).
    Totals totals() const;
    /// sum_j h_j len_j: the reconstructed depth integrated over the line.
    Real depth_integral() const;
    /// Momentum given to the water since t = 0 by the walls and by the bed (time integrals of
    /// the wall pressures and of the bed forces, with the integrator's weights).
    Real wall_impulse() const { return m_wall_impulse; }
    Real bed_impulse() const { return m_bed_impulse; }
    /// Volume that left through open boundaries.
    Real outflow_volume() const { return m_outflow; }
    /// Particles split at fronts so far.
    std::size_t splits() const { return m_split; }

    /// Checkpoints (state.cpp): interfaces, volumes, velocities, the ends' conditions, the
    /// time, the impulses and the counters.
    void save_state(io::StateWriter &w) const;
    void load_state(io::StateReader &r);

    /// The time derivatives at state (X, u): X' (n + 1), u' (n); public for tests.  Also
    /// returns the external forces (walls, bed) and, `with_dt`, the largest stable step.
    struct Rates {
        std::vector<Real> dX, du;
        Real wall_force = 0, bed_force = 0;
        Real max_dt = 0;
    };
    void rates(const std::vector<Real> &X, const std::vector<Real> &u, Rates &out,
               bool with_dt = true);

private:
    enum class End { wall, open, free, periodic };
    void reconstruct(const std::vector<Real> &X, const std::vector<Real> &u);
    void set_faces(std::size_t j, Real len, Real e, Real u, Real se, Real su);
    void remove_outflow();
    void split_fronts();
    void check(const std::vector<Real> &X, const std::vector<Real> &u) const;

    ConservativeOptions m_opt;
    std::vector<Real> m_X, m_V, m_u;
    std::vector<ParticleId> m_id;
    ParticleId m_next_id = 1;
    std::size_t m_split = 0;
    std::function<Real(Real)> m_bed;
    End m_left = End::free, m_right = End::free;
    Real m_t = 0;
    std::size_t m_steps = 0;
    Real m_wall_impulse = 0, m_bed_impulse = 0, m_outflow = 0;

    // Work arrays of one evaluation: interface bed, cell depth and face states.
    std::vector<Real> m_bx, m_bc, m_h, m_hm, m_hp, m_um, m_up;
    std::vector<Real> m_E, m_U, m_C; // surface, velocity, centre with a ghost at each end
    std::vector<Real> m_p, m_X1, m_u1, m_dt;
    Rates m_r0, m_r1;
};

/// n particles filling [a, b] with equal segments, V_j = depth(centre) * len (the midpoint
/// rule), u_j = velocity(centre).
struct ConservativeParticles {
    std::vector<Real> X, V, u;
};
ConservativeParticles conservative_particles(Real a, Real b, std::size_t n,
                                             const std::function<Real(Real)> &depth,
                                             const std::function<Real(Real)> &velocity);

} // namespace particula::shallow_water
