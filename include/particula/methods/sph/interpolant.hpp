#pragma once
// The SPH interpolant of any field carried by the particles, at any points:
//   f(x) = sum_i (m_i / rho_i) f_i W(x - x_i, h_i),  grad f(x) = sum_i (m_i / rho_i) f_i grad W,
// (Lucy 1977; Gingold & Monaghan 1977; Monaghan 1992, "Smoothed particle hydrodynamics",
// ARA&A 30, 543), with each particle's own h (the scatter form), and two corrected forms:
// - shepard: divided by sum_i (m_i/rho_i) W (Shepard 1968): constants exactly, anywhere;
// - linear: value and gradient of the linear function a + b.(x_i - x) fitted to the f_i with
//   the weights (m_i/rho_i) W (the first-order correction of the reproducing-kernel particle
//   method, Liu, Jun & Zhang 1995): linear fields exactly, value and gradient, wherever the
//   (D+1) x (D+1) moment matrix is regular (D + 1 neighbours not on one hyperplane).
// The plain form reproduces a constant only as far as sum_i (m_i/rho_i) W = 1, which holds on a
// lattice only approximately (in 1D exactly for the cubic and quintic B-splines with h the
// spacing, whose translates sum to one and reproduce x).
#include <span>
#include <vector>

#include "particula/core/box.hpp"
#include "particula/core/types.hpp"
#include "particula/core/vec.hpp"
#include "particula/kernels/kernels.hpp"

namespace particula::sph {

enum class InterpolantForm { plain, shepard, linear };

/// The particles an interpolant sums over (borrowed).
template <int D>
struct ParticleCloud {
    Box<D> box;
    std::span<const Vec<D>> x;
    std::span<const Real> m, rho, h;
};

/// Values and gradients of one field at the points.
template <int D>
struct Interpolated {
    std::vector<Real> value;
    std::vector<Vec<D>> gradient;
};

/// The interpolant of the field f (one value per particle) at `points` with `kernel`.  Throws
/// InputError when the arrays differ in length.  A point no particle reaches gets 0 (plain) or
/// NaN (the corrected forms, undefined there), as does a singular moment matrix (linear).
template <int D>
Interpolated<D> interpolate(kernels::KernelKind kernel, const ParticleCloud<D> &cloud,
                            std::span<const Real> f, std::span<const Vec<D>> points,
                            InterpolantForm form);

extern template Interpolated<1> interpolate<1>(kernels::KernelKind, const ParticleCloud<1> &,
                                               std::span<const Real>, std::span<const Vec<1>>,
                                               InterpolantForm);
extern template Interpolated<2> interpolate<2>(kernels::KernelKind, const ParticleCloud<2> &,
                                               std::span<const Real>, std::span<const Vec<2>>,
                                               InterpolantForm);
extern template Interpolated<3> interpolate<3>(kernels::KernelKind, const ParticleCloud<3> &,
                                               std::span<const Real>, std::span<const Vec<3>>,
                                               InterpolantForm);

} // namespace particula::sph
