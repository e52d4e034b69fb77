#pragma once
// Conservative Lagrangian particles for the 2D shallow-water equations
// (`domain.dimension = 2`), in the manner of the SPH shallow-water codes (J. Rodriguez-Paz &
// J. Bonet, Comput. Struct. 83 (2005) 1396; R. Vacondio, B. D. Rogers, P. K. Stansby &
// P. Mignosa, Int. J. Numer. Meth. Fluids 71 (2013) 850).
//
// Each particle i carries a fixed volume of water V_i; the depth is the kernel sum
//
//     h_i = sum_j V_j W(x_i - x_j, l_i),
//
// so that int h dx = sum_j V_j (the kernel integrates to one).  The smoothing length l_i follows
// the particles' number density: l_i^2 n_i = eta^2 with n_i = sum_j W(x_i - x_j, l_i) (solved by
// safeguarded Newton), so that l_i = eta sqrt(a_i) with a_i = 1/n_i the particle's area.  The
// momentum equation is written with pair forces,
//
//     V_i v_i' = -(g/2) sum_j V_i [V_j + a_j (b_j - b_i)] (G_i + G_j)
//                - sum_j V_i V_j Pi_ij (G_i + G_j)/2,     G_i = L_i grad W(x_i - x_j, l_i),
//
// L_i the inverse of the particle's moment matrix (its eigenvalues clamped near one), which makes
// the kernel gradient exact for linear fields where the neighbourhood is full (Bonet & Lok 1999);
// the first part, -(g/2) V_i V_j (...), is antisymmetric in i and j: total momentum changes
// only by the bed part (the a_j (b_j - b_i) terms, zero on a flat bed) and by the walls, whose
// mirror particles push the water back, and by the buffers of open sides.  Pi_ij, active only
// between approaching particles, captures bores: the artificial viscosity of Monaghan (1992)
// with the shallow-water sound speed c = sqrt(g h) and the depth as density, or the acoustic
// Riemann solver's pressure on the jump between limited linear reconstructions of the two
// particles' velocities to the pair's midpoint (Vila 1999).
//
// Well balanced: the volumes are set at t = 0 as V_j = a_j h0(x_j).  For a lake at rest on a
// lattice (eta = h0 + b constant) the bracket V_j + a_j (b_j - b_i) = a_j (eta - b_i) is the same
// for every neighbour j (the areas and smoothing lengths, which depend only on the positions,
// are uniform), so the forces are sums of gradients over a symmetric lattice: zero to
// round-off over any bed.  Wet/dry: particles exist only where there is water, depths are sums
// of positive terms and never negative, and a front moves with its particles.
//
// Time stepping: kick-drift-kick leapfrog, dt = cfl min_i l_i / v_sig,i with the signal speed of
// Monaghan (1997), v_sig = c_i + c_j - 3 min(0, v_ij . x_ij / r).
#include <array>
#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

#include "particula/core/box.hpp"
#include "particula/core/types.hpp"
#include "particula/core/vec.hpp"
#include "particula/io/state.hpp"
#include "particula/methods/shallow_water/solver.hpp"
#include "particula/neighbours/cell_list.hpp"

namespace particula::shallow_water {

using Vec2 = Vec<2>;

/// The dissipation between approaching particles: the acoustic Riemann solver on limited
/// reconstructions of the two sides, or the artificial viscosity of Monaghan (1992) (the default).
enum class Dissipation2D { riemann, artificial_viscosity };

/// A 2x2 matrix (row major): a gradient-correction matrix or a velocity gradient dv_a/dx_b.
struct Mat2 {
    Real xx = 0, xy = 0, yx = 0, yy = 0;
    Vec2 operator*(const Vec2 &v) const { return {xx * v[0] + xy * v[1], yx * v[0] + yy * v[1]}; }
};

struct Options2D {
    Real gravity = 9.81;
    Vec2 lo{0, 0}, hi{1, 1};
    /// Per axis: wall (mirror particles, normal velocity reversed), periodic, or open (an
    /// outflow buffer: the particles beyond the side coast with their velocity, pushing on the
    /// water inside, and leave at the buffer's far edge).
    std::array<Boundary, 2> boundary{Boundary::wall, Boundary::wall};
    Real eta = 1.6;   ///< smoothing length over sqrt(area), l = eta sqrt(a)
    Real cfl = 0.3;   ///< dt = cfl min l / v_sig
    Real dt = 0;      ///< > 0: a fixed step
    Real alpha = 0.5; ///< linear artificial viscosity (Monaghan 1992)
    Real beta = 1;    ///< quadratic artificial viscosity
    Dissipation2D dissipation = Dissipation2D::artificial_viscosity;
    /// Kernel gradients corrected so that they are exact for linear fields (Bonet & Lok 1999).
    bool correct_gradients = true;
    Real spacing = 0; ///< the initial lattice spacing (> 0); l is capped at 4 eta spacing
    Real buffer = 0;  ///< width of the buffer beyond an open side
};

/// mass = sum V_i, momentum = sum V_i v_i, energy = sum V_i (|v|^2/2 + g h/2 + g b).
struct Totals2D {
    Real mass = 0;
    Vec2 momentum{0, 0};
    Real energy = 0;
};

class ConservativeSolver2D {
public:
    using Bed = std::function<Real(Real, Real)>;

    /// Particles at x (inside the box) with initial depths h0 (> 0) and velocities v: the volumes
    /// are V_j = a_j h0_j with the particles' areas a_j = 1/n_j (see the header comment).
    ConservativeSolver2D(Options2D options, std::vector<Vec2> x, const std::vector<Real> &h0,
                         std::vector<Vec2> v, Bed bed = {});

    const Options2D &options() const { return m_opt; }
    Real time() const { return m_t; }
    std::size_t steps() const { return m_steps; }
    std::size_t size() const { return m_x.size(); }
    const std::vector<Vec2> &x() const { return m_x; }
    const std::vector<Vec2> &v() const { return m_v; }
    const std::vector<Real> &volumes() const { return m_V; }
    /// Kernel-sum depths, areas 1/n and smoothing lengths at the current positions.
    const std::vector<Real> &depths() const { return m_h; }
    const std::vector<Real> &areas() const { return m_a; }
    const std::vector<Real> &smoothing() const { return m_l; }
    const std::vector<ParticleId> &ids() const { return m_id; }
    Real bed(const Vec2 &x) const { return m_bed ? m_bed(x[0], x[1]) : 0; }

    /// One leapfrog step of min(CFL step, t_stop - t), landing exactly on t_stop when it limits.
    Real step(Real t_stop);

    Totals2D totals() const;
    /// sum_i h_i a_i: the depth integrated over the particles' areas.
    Real depth_integral() const;
    /// The depth field in scatter form, h(p) = sum_j V_j W(p - x_j, l_j) (mirror particles
    /// included): its integral over the domain is sum_j V_j exactly, each kernel integrating to
    /// one (the part of a kernel beyond a wall is the part of its mirror inside).  The particles'
    /// depths() are the gather form, with each particle's own l_i in every term.
    Real scatter_depth(const Vec2 &p) const;
    /// Momentum given to the water by the walls (and the mirrors of open sides) and by the bed
    /// since t = 0.
    const Vec2 &wall_impulse() const { return m_wall_impulse; }
    const Vec2 &bed_impulse() const { return m_bed_impulse; }
    /// Whether particle i is inside the domain (not in the buffer beyond an open side); totals()
    /// and the errors count those inside.
    bool inside(std::size_t i) const;
    /// Volume and momentum of the particles that left the buffers of open sides since t = 0.
    Real outflow_volume() const { return m_outflow_volume; }
    const Vec2 &outflow_momentum() const { return m_outflow_momentum; }
    /// The accelerations at the current state (for tests), and the wall and bed forces.
    const std::vector<Vec2> &accelerations() const { return m_acc; }
    const Vec2 &wall_force() const { return m_wall_force; }
    const Vec2 &bed_force() const { return m_bed_force; }

    /// Checkpoints (state.cpp): every member that carries from step to step, the smoothing
    /// lengths among them (the next solve starts from them) and the forces of now.
    void save_state(io::StateWriter &w) const;
    void load_state(io::StateReader &r);

private:
    void add_ghosts();
    void smoothing_and_depth();
    Real solve_smoothing(std::size_t i, std::vector<Real> &r2) const;
    void depth_and_gradients(std::size_t i);
    Real riemann_viscosity(std::size_t i, std::size_t j, const Vec2 &dx, Real r) const;
    void accelerations_now();
    void extrapolate_buffers();
    void feed_inflow();
    void remove_outflow();
    void wrap_and_reflect();
    void check() const;

    Options2D m_opt;
    Box<2> m_box;
    Bed m_bed;
    std::vector<Vec2> m_x, m_v, m_acc;
    std::vector<Real> m_V, m_h, m_a, m_l, m_b, m_vsig;
    /// The per-particle scalar columns a checkpoint saves, by their record names (of a const
    /// solver for saving, of a mutable one for loading).
    template <class Self>
    static auto scalar_columns(Self &s) {
        using Column = decltype(&s.m_V);
        return std::array<std::pair<const char *, Column>, 6>{{{"sw2.V", &s.m_V},
                                                               {"sw2.h", &s.m_h},
                                                               {"sw2.a", &s.m_a},
                                                               {"sw2.l", &s.m_l},
                                                               {"sw2.b", &s.m_b},
                                                               {"sw2.vsig", &s.m_vsig}}};
    }
    std::vector<ParticleId> m_id;
    Real m_t = 0;
    std::size_t m_steps = 0;
    Real m_lmax = 0, m_lcap = 0;
    Vec2 m_wall_impulse{0, 0}, m_bed_impulse{0, 0};
    Vec2 m_wall_force{0, 0}, m_bed_force{0, 0};
    Real m_outflow_volume = 0;
    Vec2 m_outflow_momentum{0, 0};

    // Real particles and mirror particles (appended): positions, velocities, and for a mirror
    // the real particle it mirrors (src).
    std::vector<Vec2> m_ex, m_ev;
    std::vector<std::size_t> m_src;
    std::vector<unsigned char> m_flip;   // per mirror: bit 0 x reflected, bit 1 y reflected
    std::vector<unsigned char> m_buffer; // per particle: 1 in the buffer beyond an open side
    // Per real particle: the gradient-correction matrix and the velocity gradient (a mirror
    // takes its source's, reflected).
    std::vector<Mat2> m_L, m_Dv;
    std::vector<Vec2> m_fwall, m_fbed; // per particle: the parts of its force from walls, bed
    neighbours::CellList<2> m_cells;
};

} // namespace particula::shallow_water
