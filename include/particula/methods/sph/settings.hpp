#pragma once
// Run-time choices of the SPH method and the initial data it starts from.  The factory fills
// these from a case file; tests fill them directly.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "particula/core/box.hpp"
#include "particula/core/types.hpp"
#include "particula/core/vec.hpp"

namespace particula::sph {

/// Equations of motion: symmetric SPH with the kernel gradient averaged over the pair and no
/// grad-h terms (Monaghan 1992, "Smoothed particle hydrodynamics", ARA&A 30, 543; the
/// equations of the MIT 18.336 particle-methods lecture), or the grad-h density-energy form
/// (Springel & Hernquist 2002; Price 2012).
enum class Scheme { monaghan_1992, gradh };
/// Density by kernel summation, rho_k = sum_i m_i W_ki, or evolved by the continuity equation,
/// drho_k/dt = sum_i m_i (v_k - v_i) . grad W_ki (started from the summation).
enum class Density { summation, continuity };
/// Smoothing length: adaptive, h = eta (m/rho)^(1/D) (solved with the summation density, taken
/// from the evolved density with the continuity equation), or one fixed global h.
enum class SmoothingLength { adaptive, fixed };
/// Pressure term of the energy equation: the particle's own p_k/rho_k^2 (the standard form,
/// the first law with the continuity equation) or the neighbour's p_i/rho_i^2 (as the lecture
/// writes it).  With the symmetric momentum equation both conserve the total energy.
enum class EnergyForm { own, neighbour };
enum class Eos { ideal, isothermal };
/// Time-dependent viscosity switch: none (alpha fixed), Morris & Monaghan (1997), or the
/// simplified Cullen & Dehnen (2010) switch of Price et al. (2018).
enum class ViscositySwitch { none, morris_monaghan, cullen_dehnen };
/// Time steps: one global step (the smallest criterion of any particle), or individual steps
/// on power-of-two bins of a block (Gadget's and SWIFT's hierarchical scheme).
enum class TimeSteps { global, individual };
/// Per-axis boundary: periodic wrap, reflecting wall (mirror particles), or open.
enum class Boundary { periodic, wall, open };

struct Settings {
    Scheme scheme = Scheme::gradh;
    Density density = Density::summation;
    SmoothingLength smoothing = SmoothingLength::adaptive;
    Real h_fixed = 0; ///< the fixed h; 0: the median h of the initial adaptive solve
    /// Energy equation's pressure term; none: the scheme's own (see energy_form()).
    std::optional<EnergyForm> energy;
    Eos eos = Eos::ideal;
    Real gamma = 1.4;
    Real sound_speed = 1;    ///< isothermal EOS only
    Real eta = 1.2;          ///< h = eta (m/rho)^(1/D)
    Real h_tolerance = 1e-4; ///< relative Newton step that ends the h-rho solve
    int h_max_iterations = 100;
    // Artificial viscosity (Monaghan 1997, signal-velocity form).
    Real alpha = 1;          ///< fixed alpha, or alpha_max with a switch
    Real alpha_min = 0.1;    ///< floor of the time-dependent switch
    Real beta = 2;           ///< v_sig = c_i + c_j - beta w_ij
    Real decay_length = 0.1; ///< tau = h / (decay_length c)
    ViscositySwitch viscosity_switch = ViscositySwitch::none;
    bool balsara = false; ///< Balsara (1995) shear limiter
    // Artificial conductivity (Price 2008): v_sig^u = sqrt(|p_i - p_j| / rho_ij).
    Real alpha_u = 1; ///< fixed alpha_u, or its maximum with the switch
    /// Time-dependent alpha_u (Price 2008, sec. 4; the rates of SPHENIX, Borrow et al. 2022):
    /// d alpha_u/dt = beta_u H |lap u| / sqrt(u) - alpha_u v_sig / H, H = support * h, so that
    /// conductivity acts where u has a kink on the kernel scale and decays where u is smooth.
    bool conductivity_switch = false;
    Real conductivity_beta = 1;
    // Time step: CFL on the signal velocity and the force criterion.
    Real cfl = 0.3;
    Real force_factor = 0.25;
    Real dt_max = 1e30;
    TimeSteps time_steps = TimeSteps::global;
    /// Individual steps: bins 0 .. time_bins - 1, bin b stepping block / 2^b.
    int time_bins = 16;
    /// Individual steps: no particle's step more than this factor (a power of two) above a
    /// neighbour's (Saitoh & Makino 2009); 0 turns the limiter off.
    int limiter = 4;
    /// Individual steps: a particle beside a neighbour whose pressure is more than this factor
    /// above its own takes at least that neighbour's bin (the limiter's factor 1 across
    /// shocks); 0 turns it off.
    Real limiter_jump = 0;
    /// Re-sort particles by cell every this many steps (memory locality); 0 never.
    int sort_every = 16;
    /// Skin of the density loop's Verlet lists, in kernel supports at the median h; 0 queries
    /// the cell list afresh every step.
    Real verlet_skin = 0.15;
    /// Distributed runs (MPI): the particles are shared out again when the largest work of a
    /// rank exceeds the mean by this factor.
    Real rebalance_imbalance = 1.1;
};

/// Initial particle data in D dimensions.
template <int D>
struct InitialData {
    Box<D> box;
    std::array<Boundary, D> boundary{};
    std::vector<Vec<D>> x;
    std::vector<Vec<D>> v;
    std::vector<Real> m;
    std::vector<Real> e; ///< specific internal energy
    std::vector<Real> h; ///< initial guess of the smoothing length (solved on start)
};

/// An exact solution the run is compared with: either a profile along x (planar problems)
/// or a radial profile about `centre`.
struct ExactState {
    Real rho = 0, v = 0, p = 0, e = 0;
};
struct ExactSolution {
    enum class Geometry { along_x, radial } geometry = Geometry::along_x;
    /// Velocity compared: the x component (tubes), the radial or the azimuthal one.
    enum class Velocity { x, radial, azimuthal } velocity = Velocity::x;
    std::array<Real, 3> centre{0, 0, 0};
    Real lo = 0, hi = 1; ///< range of x or r sampled for the "exact" curve
    /// The state at a coordinate (x or r) and time; empty when there is no exact solution.
    std::function<ExactState(Real coordinate, Real time)> at;
    bool has_energy = true; ///< whether e (and p) are compared
};

/// Whether the grad-h factor Omega enters (adaptive h solved with the summation density).
inline bool uses_omega(const Settings &s) {
    return s.scheme == Scheme::gradh && s.density == Density::summation &&
           s.smoothing == SmoothingLength::adaptive;
}

/// The energy equation's pressure term: as set, else the grad-h scheme's own p_k/(Omega_k
/// rho_k^2) and the symmetric scheme's neighbour p_i/rho_i^2.
inline EnergyForm energy_form(const Settings &s) {
    if (s.energy) return *s.energy;
    return s.scheme == Scheme::gradh ? EnergyForm::own : EnergyForm::neighbour;
}

std::string to_string(Scheme s);
std::string to_string(ViscositySwitch s);

} // namespace particula::sph
