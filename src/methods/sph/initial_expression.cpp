// SPH initial data from expressions: density, velocity components and pressure (or specific
// internal energy) as functions of x, y, z, sampled at the points of a lattice.  Masses follow
// from the density: every lattice point owns the same volume V / N, so m_i = rho(x_i) V / N,
// and the smoothing length starts at eta (V / N)^(1/D) (the solve then adapts it).
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "initial_sources.hpp"
#include "particula/expr/expression.hpp"

namespace particula::sph {

namespace {

/// The point as the expressions' (x, y, z); axes beyond the dimension are 0.
template <int D>
std::array<Real, 3> xyz(const Vec<D> &p) {
    std::array<Real, 3> out{0, 0, 0};
    for (int a = 0; a < D; ++a) out[std::size_t(a)] = p[a];
    return out;
}

std::string where(const std::array<Real, 3> &x, int dimension) {
    if (dimension == 1) return fmt::format("x = {}", x[0]);
    if (dimension == 2) return fmt::format("(x, y) = ({}, {})", x[0], x[1]);
    return fmt::format("(x, y, z) = ({}, {}, {})", x[0], x[1], x[2]);
}

/// The value of `f` at x, which must be finite (and positive or non-negative as asked).
Real value_at(const io::KeyReader &in, const char *key, const expr::Expression &f,
              const std::array<Real, 3> &x, int dimension, bool positive, bool non_negative) {
    const Real v = f(x);
    const bool ok = std::isfinite(v) && (!positive || v > 0) && (!non_negative || v >= 0);
    if (!ok)
        in.fail(key, fmt::format("is {} at {} (must be {})", v, where(x, dimension),
                                 positive       ? "finite and > 0"
                                 : non_negative ? "finite and >= 0"
                                                : "finite"));
    return v;
}

} // namespace

template <int D>
InitialData<D> expression_initial(io::KeyReader &in, const Box<D> &box,
                                  const std::array<Boundary, D> &boundary, std::size_t count,
                                  Lattice kind, const Settings &s) {
    const expr::Expression rho = in.expression("initial.density");
    const char *velocity_keys[3] = {"initial.vx", "initial.vy", "initial.vz"};
    std::array<expr::Expression, 3> v;
    for (int a = 0; a < D; ++a) v[std::size_t(a)] = in.expression(velocity_keys[a]);
    // An ideal gas takes its pressure or its energy; an isothermal one neither.
    const bool ideal = s.eos == Eos::ideal;
    const bool by_energy = ideal && in.has("initial.internal_energy");
    const char *thermal_key = by_energy ? "initial.internal_energy" : "initial.pressure";
    expr::Expression thermal;
    if (ideal) thermal = in.expression(thermal_key);

    InitialData<D> ic;
    ic.box = box;
    ic.boundary = boundary;
    // As uniform_box: `count` points along x (a body-centred cell holds two).
    const Real cell = kind == Lattice::bcc ? std::pow(Real(2), Real(1) / Real(D)) : Real(1);
    const Real spacing = box.length(0) / Real(count) * cell;
    ic.x = kind == Lattice::relaxed ? relaxed_points<D>(box, spacing)
                                    : lattice<D>(box.lo, box.hi, spacing, kind);
    const std::size_t n = ic.x.size();
    const Real volume = box.volume();
    const Real h = s.eta * std::pow(volume / Real(n), Real(1) / Real(D));
    ic.v.resize(n);
    ic.m.resize(n);
    ic.e.resize(n);
    ic.h.assign(n, h);
    for (std::size_t i = 0; i < n; ++i) {
        const auto x = xyz<D>(ic.x[i]);
        const Real r = value_at(in, "initial.density", rho, x, D, true, false);
        ic.m[i] = r * volume / Real(n);
        for (int a = 0; a < D; ++a)
            ic.v[i][a] = value_at(in, velocity_keys[a], v[std::size_t(a)], x, D, false, false);
        const Real q = ideal ? value_at(in, thermal_key, thermal, x, D, false, true) : Real(0);
        ic.e[i] = by_energy ? q : internal_energy(s, r, q);
    }
    return ic;
}

#define PARTICULA_EXPRESSION_INITIAL(D)                                                            \
    template InitialData<D> expression_initial<D>(io::KeyReader &, const Box<D> &,                 \
                                                  const std::array<Boundary, D> &, std::size_t,    \
                                                  Lattice, const Settings &);
PARTICULA_EXPRESSION_INITIAL(1)
PARTICULA_EXPRESSION_INITIAL(2)
PARTICULA_EXPRESSION_INITIAL(3)
#undef PARTICULA_EXPRESSION_INITIAL

} // namespace particula::sph
