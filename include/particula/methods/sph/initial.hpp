#pragma once
// Initial conditions for the SPH test suite: lattices (cubic, body-centred), shock tubes with
// density contrasts by spacing or by mass, the Sedov blast, Noh, Gresho and Kelvin-Helmholtz.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "particula/core/box.hpp"
#include "particula/core/error.hpp"
#include "particula/core/vec.hpp"
#include "particula/io/memory.hpp"
#include "particula/methods/sph/settings.hpp"

namespace particula::sph {

enum class Lattice { cubic, bcc, relaxed }; ///< relaxed: a glass (initial_expression)
enum class Contrast { spacing, mass };

/// Points of a lattice filling [lo, hi): along each axis n = round(L / spacing) cells of side
/// L / n (at least one), a point at each cell centre; `bcc` adds the body centres (in 2D the
/// centred rectangular lattice).  The points of a periodic box continue seamlessly across it.
template <int D>
std::vector<Vec<D>> lattice(const Vec<D> &lo, const Vec<D> &hi, Real spacing, Lattice kind) {
    if (!(spacing > 0)) throw InputError("sph: lattice spacing must be positive");
    std::array<std::size_t, 3> n{1, 1, 1};
    Vec<D> d{};
    double points = kind == Lattice::bcc ? 2 : 1; // counted in floating point: never wraps
    for (int a = 0; a < D; ++a) {
        const Real L = hi[a] - lo[a];
        points *= std::max(Real(1), std::round(L / spacing));
    }
    // About 2 KB a particle (the engine's columns, neighbour lists and output buffers; measured
    // as the growth of the peak resident size from sedov_3d at 32^3 to 64^3 particles).
    io::check_memory("sph: the initial lattice", points, 2048,
                     "make particles.count smaller (or the density contrast milder)");
    if (points > double(std::size_t(1) << 31))
        throw InputError("sph: lattice too large (over 2^31 points)");
    std::size_t total = 1;
    for (int a = 0; a < D; ++a) {
        const Real L = hi[a] - lo[a];
        const auto na = std::max<std::size_t>(1, std::size_t(std::llround(L / spacing)));
        n[std::size_t(a)] = na;
        d[a] = L / Real(na);
        total *= na;
    }
    std::vector<Vec<D>> x;
    x.reserve(kind == Lattice::bcc ? 2 * total : total);
    const int copies = kind == Lattice::bcc ? 2 : 1;
    for (int c = 0; c < copies; ++c) {
        // Body-centred copies at 1/4 and 3/4 of each cell: symmetric under the mirror walls.
        const Real shift = copies == 1 ? Real(0.5) : (c == 0 ? Real(0.25) : Real(0.75));
        for (std::size_t k = 0; k < n[2]; ++k)
            for (std::size_t j = 0; j < n[1]; ++j)
                for (std::size_t i = 0; i < n[0]; ++i) {
                    const std::array<std::size_t, 3> idx{i, j, k};
                    Vec<D> p;
                    for (int a = 0; a < D; ++a) {
                        p[a] = lo[a] + (Real(idx[std::size_t(a)]) + shift) * d[a];
                    }
                    x.push_back(p);
                }
    }
    return x;
}

/// The volume of a lattice cell per point for a given spacing.
inline Real points_per_cell(Lattice kind) { return kind == Lattice::bcc ? 2 : 1; }

/// Append a uniform region [lo, hi) of density rho, velocity field v(x), energy e(x), with
/// particles of equal mass rho V / N on a lattice of the given spacing.
template <int D, class VelFn, class EFn>
void add_region(InitialData<D> &out, const Vec<D> &lo, const Vec<D> &hi, Real spacing, Lattice kind,
                Real rho, Real eta, VelFn &&velocity, EFn &&energy) {
    const auto pts = lattice<D>(lo, hi, spacing, kind);
    Real volume = 1;
    for (int a = 0; a < D; ++a) volume *= hi[a] - lo[a];
    const Real m = rho * volume / Real(pts.size());
    const Real h = eta * std::pow(volume / Real(pts.size()), Real(1) / Real(D));
    for (const auto &p : pts) {
        out.x.push_back(p);
        out.v.push_back(velocity(p));
        out.m.push_back(m);
        out.e.push_back(energy(p));
        out.h.push_back(h);
    }
}

/// A primitive state (density, x velocity, pressure).
struct Primitive {
    Real rho = 1, v = 0, p = 1;
};

/// Specific internal energy of an ideal gas (or the isothermal placeholder c^2).
inline Real internal_energy(const Settings &s, Real rho, Real p) {
    if (s.eos == Eos::isothermal) return s.sound_speed * s.sound_speed;
    return p / ((s.gamma - 1) * rho);
}

/// Shock tube along x: `left` in [lo_x, x0), `right` in [x0, hi_x); `count` particles along
/// x in the left state; the right state's spacing follows the density ratio (Contrast::spacing,
/// equal masses up to the rounding of lattice counts) or equals the left one (Contrast::mass).
template <int D>
InitialData<D> riemann_tube(const Box<D> &box, const std::array<Boundary, D> &boundary, Real x0,
                            const Primitive &left, const Primitive &right, std::size_t count,
                            Lattice kind, Contrast contrast, const Settings &s) {
    InitialData<D> ic;
    ic.box = box;
    ic.boundary = boundary;
    const Real dl = (x0 - box.lo[0]) / Real(count);
    const Real dr =
        contrast == Contrast::spacing ? dl * std::pow(left.rho / right.rho, Real(1) / Real(D)) : dl;
    const Real cell = kind == Lattice::bcc ? std::pow(Real(2), Real(1) / Real(D)) : Real(1);
    Vec<D> lo = box.lo, hi = box.hi;
    hi[0] = x0;
    add_region<D>(
        ic, lo, hi, dl * cell, kind, left.rho, s.eta,
        [&](const Vec<D> &) {
            Vec<D> v{};
            v[0] = left.v;
            return v;
        },
        [&](const Vec<D> &) { return internal_energy(s, left.rho, left.p); });
    lo[0] = x0;
    hi[0] = box.hi[0];
    add_region<D>(
        ic, lo, hi, dr * cell, kind, right.rho, s.eta,
        [&](const Vec<D> &) {
            Vec<D> v{};
            v[0] = right.v;
            return v;
        },
        [&](const Vec<D> &) { return internal_energy(s, right.rho, right.p); });
    return ic;
}

/// A uniform periodic lattice with `count` particles per unit length along x.
template <int D>
InitialData<D> uniform_box(const Box<D> &box, const std::array<Boundary, D> &boundary,
                           std::size_t count, Lattice kind, Real rho, Real e, const Settings &s) {
    InitialData<D> ic;
    ic.box = box;
    ic.boundary = boundary;
    const Real cell = kind == Lattice::bcc ? std::pow(Real(2), Real(1) / Real(D)) : Real(1);
    const Real spacing = box.length(0) / Real(count) * cell;
    add_region<D>(
        ic, box.lo, box.hi, spacing, kind, rho, s.eta, [](const Vec<D> &) { return Vec<D>{}; },
        [&](const Vec<D> &) { return e; });
    return ic;
}

/// Sedov blast: add `energy` to the particles within the kernel support of `centre`, each
/// getting a share proportional to W(r, h) (the kernel-smoothed point source used by Phantom's
/// set-up), so that the total injected energy is exactly `energy`.
template <int D, class K>
void inject_energy(InitialData<D> &ic, const Vec<D> &centre, Real energy) {
    Real hmin = ic.h.front();
    for (Real h : ic.h) hmin = std::min(hmin, h);
    std::vector<Real> w(ic.x.size(), 0);
    Real sum = 0;
    for (std::size_t i = 0; i < ic.x.size(); ++i) {
        const Real r = norm(ic.box.separation(ic.x[i], centre));
        w[i] = K::w(r, hmin);
        sum += w[i];
    }
    if (!(sum > 0)) throw InputError("sph: no particle near the Sedov centre");
    for (std::size_t i = 0; i < ic.x.size(); ++i)
        if (w[i] > 0) ic.e[i] += energy * w[i] / (sum * ic.m[i]);
}

} // namespace particula::sph
