// Reads an SPH case: every key through the key table of keys.cpp, validated here, then the
// initial data from the generators of initial.hpp, from expressions or from a file
// (initial_sources.hpp).
#include "particula/methods/sph/factory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "exact_solutions.hpp"
#include "initial_sources.hpp"
#include "particula/kernels/kernels.hpp"
#include "particula/methods/sph/initial.hpp"
#include "particula/methods/sph/keys.hpp"
#include "particula/methods/sph/simulation.hpp"

namespace particula::sph {

namespace {

Settings read_settings(io::KeyReader &in, kernels::KernelKind &kernel) {
    Settings s;
    s.scheme = in.choice("sph.scheme", scheme_names());
    s.density = in.choice("sph.density", density_names());
    s.smoothing = in.choice("sph.smoothing_length", smoothing_length_names());
    s.h_fixed = in.real("sph.h_fixed");
    s.energy = in.choice("sph.energy", energy_form_names());
    try {
        kernel = kernels::kernel_from_name(in.string("sph.kernel"));
    } catch (const InputError &err) {
        in.fail("sph.kernel", err.what());
    }
    s.eta = in.real("sph.eta");
    s.h_tolerance = in.real("sph.h_tolerance");
    s.h_max_iterations = int(in.integer("sph.h_max_iterations"));
    s.eos = in.choice("eos.kind", eos_names());
    s.gamma = in.real("eos.gamma");
    s.sound_speed = in.real("eos.sound_speed");
    s.alpha = in.real("sph.viscosity.alpha");
    s.beta = in.real("sph.viscosity.beta");
    s.viscosity_switch = in.choice("sph.viscosity.switch", viscosity_switch_names());
    s.alpha_min = in.real("sph.viscosity.alpha_min");
    s.decay_length = in.real("sph.viscosity.decay");
    s.balsara = in.boolean("sph.viscosity.balsara");
    s.alpha_u = in.real("sph.conductivity.alpha");
    s.conductivity_switch = in.choice("sph.conductivity.switch", conductivity_switch_names());
    s.conductivity_beta = in.real("sph.conductivity.beta");
    s.cfl = in.real("sph.cfl");
    s.force_factor = in.real("sph.force_factor");
    s.dt_max = in.real("sph.dt_max");
    s.time_steps = in.choice("sph.time_steps", time_steps_names());
    s.time_bins = int(in.integer("sph.time_bins"));
    s.limiter = int(in.integer("sph.limiter"));
    if (s.limiter == 1 || (s.limiter & (s.limiter - 1)) != 0)
        in.fail("sph.limiter", fmt::format("give 0 (no limiter) or a power of two of at least 2, "
                                           "not {}",
                                           s.limiter));
    s.limiter_jump = in.real("sph.limiter_jump");
    if (s.limiter_jump > 0 && !(s.limiter_jump > 1))
        in.fail("sph.limiter_jump",
                fmt::format("give 0 (off) or a pressure ratio above 1, not {}", s.limiter_jump));
    s.sort_every = int(in.integer("sph.sort_every"));
    s.verlet_skin = in.real("sph.verlet_skin");
    s.rebalance_imbalance = in.real("mpi.rebalance_imbalance");
    return s;
}

Primitive read_state(io::KeyReader &in, const std::string &prefix) {
    Primitive w;
    w.rho = in.real(prefix + ".rho");
    w.v = in.real(prefix + ".v");
    w.p = in.real(prefix + ".p");
    return w;
}

template <int D>
Vec<D> read_vec(io::KeyReader &in, const std::string &key) {
    const auto vals = in.reals(key);
    if (vals.size() != std::size_t(D))
        in.fail(key, fmt::format("give {} values, one per axis (domain.dimension = {})", D, D));
    Vec<D> v;
    for (int a = 0; a < D; ++a) v[a] = vals[std::size_t(a)];
    return v;
}

/// What every set-up shares: the box, its boundaries, the particle count and lattice.
template <int D>
struct Geometry {
    Box<D> box;
    std::array<Boundary, D> boundary{};
    Boundary kind = Boundary::periodic; ///< domain.boundary as given
    Vec<D> lo, hi;
    std::array<Real, 3> mid{0, 0, 0};
    std::size_t count = 0;
    Lattice lattice = Lattice::cubic;
};

template <int D>
Geometry<D> read_geometry(io::KeyReader &in, const std::string &kind) {
    Geometry<D> g;
    g.count = std::size_t(in.integer("particles.count"));
    g.lattice = in.choice("particles.lattice", lattice_names());
    if (g.lattice == Lattice::relaxed && kind != "expression")
        in.fail("particles.lattice", "relaxed (a glass) is for initial.kind = \"expression\"; "
                                     "here cubic or bcc");
    g.lo = read_vec<D>(in, "domain.lo");
    g.hi = read_vec<D>(in, "domain.hi");
    for (int a = 0; a < D; ++a)
        if (!(g.hi[a] > g.lo[a])) in.fail("domain.hi", "every upper bound must exceed domain.lo");
    g.kind = in.choice("domain.boundary", boundary_names());
    // Tubes: the boundary applies along x, the other axes are periodic; otherwise to every axis.
    std::array<bool, D> periodic{};
    for (int a = 0; a < D; ++a) {
        g.boundary[std::size_t(a)] = (kind == "riemann" && a > 0) ? Boundary::periodic : g.kind;
        periodic[std::size_t(a)] = g.boundary[std::size_t(a)] == Boundary::periodic;
    }
    g.box = Box<D>(g.lo, g.hi, periodic);
    for (int a = 0; a < D; ++a) g.mid[std::size_t(a)] = 0.5 * (g.lo[a] + g.hi[a]);
    return g;
}

template <int D>
Vec<D> centre_of(const Geometry<D> &g) {
    Vec<D> c;
    for (int a = 0; a < D; ++a) c[a] = g.mid[std::size_t(a)];
    return c;
}

template <int D>
InitialData<D> set_up_riemann(io::KeyReader &in, const Geometry<D> &g, const Settings &s,
                              ExactSolution &exact) {
    const Primitive left = read_state(in, "initial.left");
    const Primitive right = read_state(in, "initial.right");
    const Real x0 = in.real("initial.x0");
    const Contrast contrast = in.choice("particles.contrast", contrast_names());
    auto ic = riemann_tube<D>(g.box, g.boundary, x0, left, right, g.count, g.lattice, contrast, s);
    if (s.eos == Eos::ideal) {
        exact = riemann_exact(left, right, x0, s.gamma, g.lo[0], g.hi[0]);
        if (g.kind == Boundary::periodic) exact.at = nullptr; // two interacting interfaces
    }
    return ic;
}

/// A uniform ideal gas of density rho and pressure p0 at rest on the lattice (the blasts).
template <int D>
InitialData<D> ideal_gas_at_rest(io::KeyReader &in, const Geometry<D> &g, const Settings &s,
                                 Real rho, Real p0, const char *problem) {
    if (s.eos != Eos::ideal) in.fail("eos.kind", fmt::format("{} needs an ideal gas", problem));
    return uniform_box<D>(g.box, g.boundary, g.count, g.lattice, rho, internal_energy(s, rho, p0),
                          s);
}

template <int D>
InitialData<D> set_up_sedov(io::KeyReader &in, const Geometry<D> &g, const Settings &s,
                            kernels::KernelKind kernel, ExactSolution &exact) {
    const Real energy = in.real("initial.energy");
    const Real rho = in.real("initial.rho");
    const Real p0 = in.real("initial.p0");
    auto ic = ideal_gas_at_rest(in, g, s, rho, p0, "the Sedov blast");
    const Vec<D> c = centre_of(g);
    kernels::with_kernel<D>(kernel, [&](auto k) { inject_energy<D, decltype(k)>(ic, c, energy); });
    exact = sedov_exact(D, energy, rho, s.gamma, p0, g.mid, 0.5 * (g.hi[0] - g.lo[0]));
    return ic;
}

template <int D>
InitialData<D> set_up_noh(io::KeyReader &in, const Geometry<D> &g, const Settings &s,
                          ExactSolution &exact) {
    const Real rho = in.real("initial.rho");
    const Real speed = in.real("initial.speed");
    const Real p0 = in.real("initial.p0");
    auto ic = ideal_gas_at_rest(in, g, s, rho, p0, "the Noh problem");
    const Vec<D> c = centre_of(g);
    for (std::size_t i = 0; i < ic.x.size(); ++i) {
        const Vec<D> d = ic.x[i] - c;
        const Real r = norm(d);
        ic.v[i] = r > 0 ? (-speed / r) * d : Vec<D>{};
    }
    exact = noh_exact(D, rho, speed, s.gamma, g.mid, 0.5 * (g.hi[0] - g.lo[0]));
    return ic;
}

InitialData<2> set_up_gresho(io::KeyReader &in, const Geometry<2> &g, const Settings &s,
                             ExactSolution &exact) {
    if (s.eos != Eos::ideal) in.fail("eos.kind", "the Gresho vortex needs an ideal gas");
    const Real rho = in.real("initial.rho");
    const Real p_offset = in.real("initial.p0");
    auto ic = uniform_box<2>(g.box, g.boundary, g.count, g.lattice, rho, 0, s);
    exact = gresho_exact(rho, p_offset, g.mid);
    const Vec<2> c{{g.mid[0], g.mid[1]}};
    for (std::size_t i = 0; i < ic.x.size(); ++i) {
        const Vec<2> d = g.box.separation(ic.x[i], c);
        const Real r = norm(d);
        const ExactState st = exact.at(r, 0);
        ic.v[i] = r > 0 ? Vec<2>{{-st.v * d[1] / r, st.v * d[0] / r}} : Vec<2>{};
        ic.e[i] = internal_energy(s, rho, st.p);
    }
    return ic;
}

/// The Kelvin-Helmholtz strip: densities, speeds and the seed of the instability.
struct ShearFlow {
    Real rho_in, rho_out, p, speed, amp, sigma;
    Real y1, y2, Lx, Ly, x_lo;
    /// The velocity of the flow outside (inner = false) or inside the strip at x.
    Vec<2> velocity(bool inner, const Vec<2> &x) const {
        const Real k = 2 * std::numbers::pi * 2 / Lx;
        const Real gy = std::exp(-(x[1] - y1) * (x[1] - y1) / (2 * sigma * sigma)) +
                        std::exp(-(x[1] - y2) * (x[1] - y2) / (2 * sigma * sigma));
        return Vec<2>{{inner ? speed : -speed, amp * std::sin(k * (x[0] - x_lo)) * gy}};
    }
};

// McNally, Lyra & Passy, ApJS 201 (2012) 18: density and v_x ramps
// q = q_out + (q_in - q_out)/2 exp(-(0.25 Ly - |y'|)/L) outside, mirrored inside, where y' is
// the distance from the strip's centre line.  The sharp lattices are stretched along y so that
// each particle keeps its share of the mass (a stretch map, as Phantom's set-ups do).
void smooth_interfaces(InitialData<2> &ic, const Geometry<2> &g, const ShearFlow &f, Real L,
                       const Settings &s) {
    const Real ym = g.lo[1] + 0.5 * f.Ly;
    auto ramp = [&](Real y, Real q_out, Real q_in) {
        const Real d = std::abs(y - ym) - 0.25 * f.Ly; // < 0 inside the strip
        const Real half = 0.5 * (q_in - q_out);
        return d < 0 ? q_in - half * std::exp(d / L) : q_out + half * std::exp(-d / L);
    };
    // Cumulative mass per unit x from lo[1], sharp and smooth, on a fine grid.
    const std::size_t nf = 20000;
    const Real dy = f.Ly / Real(nf);
    std::vector<Real> f_sharp(nf + 1, 0), f_smooth(nf + 1, 0);
    for (std::size_t k = 0; k < nf; ++k) {
        const Real y = g.lo[1] + (Real(k) + 0.5) * dy;
        const bool inner = y >= f.y1 && y < f.y2;
        f_sharp[k + 1] = f_sharp[k] + dy * (inner ? f.rho_in : f.rho_out);
        f_smooth[k + 1] = f_smooth[k] + dy * ramp(y, f.rho_out, f.rho_in);
    }
    for (std::size_t i = 0; i < ic.x.size(); ++i) {
        const Real t = std::clamp((ic.x[i][1] - g.lo[1]) / dy, 0.0, Real(nf) - 1e-9);
        const auto k = std::size_t(t);
        const Real mass = f_sharp[k] + (t - Real(k)) * (f_sharp[k + 1] - f_sharp[k]);
        const auto it = std::upper_bound(f_smooth.begin(), f_smooth.end(), mass);
        const auto j = std::size_t(
            std::clamp<std::ptrdiff_t>(it - f_smooth.begin() - 1, 0, std::ptrdiff_t(nf) - 1));
        const Real frac = (mass - f_smooth[j]) / (f_smooth[j + 1] - f_smooth[j]);
        const Real y = g.lo[1] + (Real(j) + std::clamp(frac, 0.0, 1.0)) * dy;
        ic.x[i][1] = std::min(y, std::nextafter(g.hi[1], g.lo[1]));
        const Real rho = ramp(y, f.rho_out, f.rho_in);
        const Real vy = f.velocity(false, Vec<2>{{ic.x[i][0], y}})[1]; // seed at the new y
        ic.v[i] = Vec<2>{{ramp(y, -f.speed, f.speed), vy}};
        ic.e[i] = internal_energy(s, rho, f.p);
        ic.h[i] = s.eta * std::sqrt(ic.m[i] / rho);
    }
}

InitialData<2> set_up_kelvin_helmholtz(io::KeyReader &in, const Geometry<2> &g, const Settings &s) {
    ShearFlow f{};
    f.rho_in = in.real("initial.rho_inner");
    f.rho_out = in.real("initial.rho_outer");
    f.p = in.real("initial.p");
    f.speed = in.real("initial.speed");
    f.amp = in.real("initial.amplitude");
    f.sigma = in.real("initial.sigma");
    const Contrast contrast = in.choice("particles.contrast", contrast_names());
    InitialData<2> ic;
    ic.box = g.box;
    ic.boundary = g.boundary;
    f.Ly = g.hi[1] - g.lo[1];
    f.Lx = g.hi[0] - g.lo[0];
    f.x_lo = g.lo[0];
    const Real d_out = f.Lx / Real(g.count);
    const Real d_in =
        contrast == Contrast::spacing ? d_out * std::sqrt(f.rho_out / f.rho_in) : d_out;
    f.y1 = g.lo[1] + 0.25 * f.Ly;
    f.y2 = g.lo[1] + 0.75 * f.Ly;
    const Real cell = g.lattice == Lattice::bcc ? std::sqrt(2.0) : 1.0;
    auto vel = [&f](bool inner) {
        return [&f, inner](const Vec<2> &x) { return f.velocity(inner, x); };
    };
    const Real e_in = internal_energy(s, f.rho_in, f.p), e_out = internal_energy(s, f.rho_out, f.p);
    add_region<2>(ic, Vec<2>{{g.lo[0], g.lo[1]}}, Vec<2>{{g.hi[0], f.y1}}, d_out * cell, g.lattice,
                  f.rho_out, s.eta, vel(false), [&](const Vec<2> &) { return e_out; });
    add_region<2>(ic, Vec<2>{{g.lo[0], f.y1}}, Vec<2>{{g.hi[0], f.y2}}, d_in * cell, g.lattice,
                  f.rho_in, s.eta, vel(true), [&](const Vec<2> &) { return e_in; });
    add_region<2>(ic, Vec<2>{{g.lo[0], f.y2}}, Vec<2>{{g.hi[0], g.hi[1]}}, d_out * cell, g.lattice,
                  f.rho_out, s.eta, vel(false), [&](const Vec<2> &) { return e_out; });
    // 0 keeps SWIFT's sharp interfaces.
    const Real L = in.real("initial.smoothing");
    if (L > 0) smooth_interfaces(ic, g, f, L, s);
    return ic;
}

template <int D>
std::unique_ptr<Simulation> build(io::KeyReader &in) {
    kernels::KernelKind kernel = kernels::kernel_kind<kernels::CubicSpline>;
    Settings s = read_settings(in, kernel);
    const std::string kind = in.choice("initial.kind");
    if (kind == "file") {
        const Boundary boundary = in.choice("domain.boundary", boundary_names());
        return make_simulation<D>(file_initial<D>(in, boundary, s), s, kernel);
    }
    const Geometry<D> g = read_geometry<D>(in, kind);
    ExactSolution exact;
    InitialData<D> ic;
    if (kind == "expression") {
        ic = expression_initial<D>(in, g.box, g.boundary, g.count, g.lattice, s);
    } else if (kind == "riemann") {
        ic = set_up_riemann<D>(in, g, s, exact);
    } else if (kind == "sedov") {
        ic = set_up_sedov<D>(in, g, s, kernel, exact);
    } else if (kind == "noh") {
        ic = set_up_noh<D>(in, g, s, exact);
    } else if (kind == "gresho") {
        if constexpr (D != 2)
            in.fail("initial.kind", "the Gresho vortex is a 2D case (domain.dimension = 2)");
        else
            ic = set_up_gresho(in, g, s, exact);
    } else { // kelvin_helmholtz
        if constexpr (D != 2)
            in.fail("initial.kind", "Kelvin-Helmholtz is a 2D case (domain.dimension = 2)");
        else
            ic = set_up_kelvin_helmholtz(in, g, s);
    }
    return make_simulation<D>(std::move(ic), s, kernel, std::move(exact));
}

} // namespace

std::unique_ptr<Simulation> make_sph(io::Config &cfg) {
    io::KeyReader in(cfg, keys());
    switch (in.integer("domain.dimension")) {
    case 1:
        return build<1>(in);
    case 2:
        return build<2>(in);
    default:
        return build<3>(in);
    }
}

} // namespace particula::sph
