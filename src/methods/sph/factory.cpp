// Reads an SPH case: every key through the Config getters, validated here, then the initial
// data from the generators of initial.hpp.
#include "particula/methods/sph/factory.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "exact_solutions.hpp"
#include "particula/kernels/kernels.hpp"
#include "particula/methods/sph/initial.hpp"
#include "particula/methods/sph/simulation.hpp"

namespace particula::sph {

namespace {

Settings read_settings(io::Config &cfg, int dim, kernels::KernelKind &kernel) {
    using io::Bounds;
    Settings s;
    s.scheme = cfg.choice("sph.scheme", {"gradh", "lecture"}, "gradh") == "gradh" ? Scheme::gradh
                                                                                  : Scheme::lecture;
    const std::string kname = cfg.string("sph.kernel", "cubic");
    try {
        kernel = kernels::kernel_from_name(kname);
    } catch (const InputError &err) {
        cfg.fail("sph.kernel", err.what());
    }
    // In 1D a B-spline with knot spacing h sums to one on a lattice of spacing h, so h = dx
    // leaves no lattice bias in the density of a uniform state (with eta = 1.2 the bias of
    // 0.2% does not shrink with resolution and flattens convergence).
    const bool bspline = kernel == kernels::kernel_kind<kernels::CubicSpline> ||
                         kernel == kernels::kernel_kind<kernels::QuinticSpline>;
    const Real default_eta =
        dim == 1 && bspline
            ? Real(1)
            : kernels::with_kernel<1>(kernel, [](auto k) { return decltype(k)::default_eta; });
    s.eta = cfg.real("sph.eta", default_eta, Bounds::between(0.8, 3));
    s.h_tolerance = cfg.real("sph.h_tolerance", 1e-4, Bounds::between(1e-14, 1e-2));
    s.h_max_iterations = int(cfg.integer("sph.h_max_iterations", 100, Bounds::between(5, 10000)));
    const std::string eos = cfg.choice("eos.kind", {"ideal", "isothermal"}, "ideal");
    s.eos = eos == "ideal" ? Eos::ideal : Eos::isothermal;
    s.gamma = cfg.real("eos.gamma", 1.4, Bounds::above(1));
    if (s.eos == Eos::isothermal)
        s.sound_speed = cfg.real("eos.sound_speed", 1, Bounds::positive());
    s.alpha = cfg.real("sph.viscosity.alpha", 1, Bounds::between(0, 10));
    s.beta = cfg.real("sph.viscosity.beta", 2, Bounds::between(0, 10));
    const std::string sw =
        cfg.choice("sph.viscosity.switch", {"none", "morris_monaghan", "cullen_dehnen"}, "none");
    s.viscosity_switch = sw == "none"              ? ViscositySwitch::none
                         : sw == "morris_monaghan" ? ViscositySwitch::morris_monaghan
                                                   : ViscositySwitch::cullen_dehnen;
    if (s.viscosity_switch != ViscositySwitch::none) {
        s.alpha_min = cfg.real("sph.viscosity.alpha_min", 0.1, Bounds::between(0, s.alpha));
        s.decay_length = cfg.real("sph.viscosity.decay", 0.1, Bounds::between(0.01, 1));
    }
    s.balsara = cfg.boolean("sph.viscosity.balsara", dim > 1);
    s.alpha_u = cfg.real("sph.conductivity.alpha", 1, Bounds::between(0, 10));
    s.conductivity_switch =
        cfg.choice("sph.conductivity.switch", {"none", "price_2008"}, "none") == "price_2008";
    if (s.conductivity_switch)
        s.conductivity_beta = cfg.real("sph.conductivity.beta", 1, Bounds::between(0, 10));
    s.cfl = cfg.real("sph.cfl", 0.3, Bounds::between(0.01, 1));
    s.force_factor = cfg.real("sph.force_factor", 0.25, Bounds::between(0.01, 1));
    s.dt_max = cfg.real("sph.dt_max", 1e30, Bounds::positive());
    s.sort_every = int(cfg.integer("sph.sort_every", 16, Bounds::between(0, 1000000)));
    s.verlet_skin = cfg.real("sph.verlet_skin", 0.15, Bounds::between(0, 1));
    return s;
}

Primitive read_state(io::Config &cfg, const std::string &prefix, const Settings &s) {
    Primitive w;
    w.rho = cfg.real(prefix + ".rho", std::nullopt, io::Bounds::positive());
    w.v = cfg.real(prefix + ".v", 0.0);
    w.p = cfg.real(prefix + ".p",
                   s.eos == Eos::ideal ? std::optional<Real>{} : std::optional<Real>{0.0},
                   io::Bounds::non_negative());
    return w;
}

template <int D>
Vec<D> read_vec(io::Config &cfg, const std::string &key, Real def) {
    const auto vals = cfg.reals(key, std::vector<Real>(std::size_t(D), def));
    if (vals.size() != std::size_t(D))
        cfg.fail(key, fmt::format("give {} values, one per axis (domain.dimension = {})", D, D));
    Vec<D> v;
    for (int a = 0; a < D; ++a) v[a] = vals[std::size_t(a)];
    return v;
}

template <int D>
std::unique_ptr<Simulation> build(io::Config &cfg) {
    using io::Bounds;
    kernels::KernelKind kernel = kernels::kernel_kind<kernels::CubicSpline>;
    Settings s = read_settings(cfg, D, kernel);
    const std::string kind =
        cfg.choice("initial.kind", {"riemann", "sedov", "noh", "gresho", "kelvin_helmholtz"});
    const auto count =
        std::size_t(cfg.integer("particles.count", std::nullopt, Bounds::between(2, 1 << 24)));
    const Lattice lattice = cfg.choice("particles.lattice", {"cubic", "bcc"}, "cubic") == "cubic"
                                ? Lattice::cubic
                                : Lattice::bcc;
    // Default domains: tubes [-0.5, 0.5] x [0, 0.125]^(D-1); boxes [-0.5, 0.5]^D, Noh [-1, 1]^D,
    // Gresho and Kelvin-Helmholtz [0, 1]^D.
    Real def_lo = -0.5, def_hi = 0.5;
    if (kind == "noh") def_lo = -1, def_hi = 1;
    if (kind == "gresho" || kind == "kelvin_helmholtz") def_lo = 0, def_hi = 1;
    Vec<D> lo = read_vec<D>(cfg, "domain.lo", def_lo);
    Vec<D> hi;
    {
        std::vector<Real> def(static_cast<std::size_t>(D), def_hi);
        if (kind == "riemann")
            for (int a = 1; a < D; ++a) def[std::size_t(a)] = lo[a] + 0.125;
        const auto vals = cfg.reals("domain.hi", def);
        if (vals.size() != std::size_t(D))
            cfg.fail("domain.hi", fmt::format("give {} values, one per axis", D));
        for (int a = 0; a < D; ++a) hi[a] = vals[std::size_t(a)];
    }
    for (int a = 0; a < D; ++a)
        if (!(hi[a] > lo[a])) cfg.fail("domain.hi", "every upper bound must exceed domain.lo");
    const std::string def_boundary = kind == "riemann" ? "walls"
                                     : kind == "noh"   ? "open"
                                                       : "periodic";
    const std::string bname =
        cfg.choice("domain.boundary", {"periodic", "walls", "open"}, def_boundary);
    const Boundary bkind = bname == "periodic" ? Boundary::periodic
                           : bname == "walls"  ? Boundary::wall
                                               : Boundary::open;
    // Tubes: the boundary applies along x, the other axes are periodic; otherwise to every axis.
    std::array<Boundary, D> boundary{};
    std::array<bool, D> periodic{};
    for (int a = 0; a < D; ++a) {
        boundary[std::size_t(a)] = (kind == "riemann" && a > 0) ? Boundary::periodic : bkind;
        periodic[std::size_t(a)] = boundary[std::size_t(a)] == Boundary::periodic;
    }
    const Box<D> box(lo, hi, periodic);
    ExactSolution exact;
    InitialData<D> ic;
    std::array<Real, 3> mid{0, 0, 0};
    for (int a = 0; a < D; ++a) mid[std::size_t(a)] = 0.5 * (lo[a] + hi[a]);

    if (kind == "riemann") {
        const Primitive left = read_state(cfg, "initial.left", s);
        const Primitive right = read_state(cfg, "initial.right", s);
        const Real x0 = cfg.real("initial.x0", mid[0]);
        if (!(x0 > lo[0] && x0 < hi[0]))
            cfg.fail("initial.x0",
                     fmt::format("must lie inside the domain ({}, {})", lo[0], hi[0]));
        const Contrast contrast =
            cfg.choice("particles.contrast", {"spacing", "mass"}, "spacing") == "spacing"
                ? Contrast::spacing
                : Contrast::mass;
        ic = riemann_tube<D>(box, boundary, x0, left, right, count, lattice, contrast, s);
        if (s.eos == Eos::ideal) {
            exact = riemann_exact(left, right, x0, s.gamma, lo[0], hi[0]);
            if (bkind == Boundary::periodic) exact.at = nullptr; // two interacting interfaces
        }
    } else if (kind == "sedov") {
        const Real energy = cfg.real("initial.energy", 1.0, Bounds::positive());
        const Real rho = cfg.real("initial.rho", 1.0, Bounds::positive());
        const Real p0 = cfg.real("initial.p0", 1e-6, Bounds::non_negative());
        if (s.eos != Eos::ideal) cfg.fail("eos.kind", "the Sedov blast needs an ideal gas");
        ic = uniform_box<D>(box, boundary, count, lattice, rho, internal_energy(s, rho, p0), s);
        Vec<D> c;
        for (int a = 0; a < D; ++a) c[a] = mid[std::size_t(a)];
        kernels::with_kernel<D>(kernel,
                                [&](auto k) { inject_energy<D, decltype(k)>(ic, c, energy); });
        exact = sedov_exact(D, energy, rho, s.gamma, p0, mid, 0.5 * (hi[0] - lo[0]));
    } else if (kind == "noh") {
        const Real rho = cfg.real("initial.rho", 1.0, Bounds::positive());
        const Real speed = cfg.real("initial.speed", 1.0, Bounds::positive());
        const Real p0 = cfg.real("initial.p0", 1e-6, Bounds::non_negative());
        if (s.eos != Eos::ideal) cfg.fail("eos.kind", "the Noh problem needs an ideal gas");
        ic = uniform_box<D>(box, boundary, count, lattice, rho, internal_energy(s, rho, p0), s);
        Vec<D> c;
        for (int a = 0; a < D; ++a) c[a] = mid[std::size_t(a)];
        for (std::size_t i = 0; i < ic.x.size(); ++i) {
            const Vec<D> d = ic.x[i] - c;
            const Real r = norm(d);
            ic.v[i] = r > 0 ? (-speed / r) * d : Vec<D>{};
        }
        exact = noh_exact(D, rho, speed, s.gamma, mid, 0.5 * (hi[0] - lo[0]));
    } else if (kind == "gresho") {
        if constexpr (D != 2) {
            cfg.fail("initial.kind", "the Gresho vortex is a 2D case (domain.dimension = 2)");
        } else {
            if (s.eos != Eos::ideal) cfg.fail("eos.kind", "the Gresho vortex needs an ideal gas");
            const Real rho = cfg.real("initial.rho", 1.0, Bounds::positive());
            const Real p_offset = cfg.real("initial.p0", 0.0, Bounds::non_negative());
            ic = uniform_box<D>(box, boundary, count, lattice, rho, 0, s);
            exact = gresho_exact(rho, p_offset, mid);
            const Vec<D> c{{mid[0], mid[1]}};
            for (std::size_t i = 0; i < ic.x.size(); ++i) {
                const Vec<D> d = box.separation(ic.x[i], c);
                const Real r = norm(d);
                const ExactState st = exact.at(r, 0);
                ic.v[i] = r > 0 ? Vec<D>{{-st.v * d[1] / r, st.v * d[0] / r}} : Vec<D>{};
                ic.e[i] = internal_energy(s, rho, st.p);
            }
        }
    } else { // kelvin_helmholtz
        if constexpr (D != 2) {
            cfg.fail("initial.kind", "Kelvin-Helmholtz is a 2D case (domain.dimension = 2)");
        } else {
            const Real rho_in = cfg.real("initial.rho_inner", 2.0, Bounds::positive());
            const Real rho_out = cfg.real("initial.rho_outer", 1.0, Bounds::positive());
            const Real p = cfg.real("initial.p", 2.5, Bounds::positive());
            const Real speed = cfg.real("initial.speed", 0.5);
            const Real amp = cfg.real("initial.amplitude", 0.1);
            const Real sigma = cfg.real("initial.sigma", 0.05 / std::sqrt(2.0), Bounds::positive());
            const Contrast contrast =
                cfg.choice("particles.contrast", {"spacing", "mass"}, "spacing") == "spacing"
                    ? Contrast::spacing
                    : Contrast::mass;
            ic.box = box;
            ic.boundary = boundary;
            const Real Ly = hi[1] - lo[1], Lx = hi[0] - lo[0];
            const Real d_out = Lx / Real(count);
            const Real d_in =
                contrast == Contrast::spacing ? d_out * std::sqrt(rho_out / rho_in) : d_out;
            const Real y1 = lo[1] + 0.25 * Ly, y2 = lo[1] + 0.75 * Ly;
            const Real cell = lattice == Lattice::bcc ? std::sqrt(2.0) : 1.0;
            auto vel = [&](bool inner) {
                return [&, inner](const Vec<2> &x) {
                    const Real k = 2 * std::numbers::pi * 2 / Lx;
                    const Real gy = std::exp(-(x[1] - y1) * (x[1] - y1) / (2 * sigma * sigma)) +
                                    std::exp(-(x[1] - y2) * (x[1] - y2) / (2 * sigma * sigma));
                    return Vec<2>{
                        {inner ? speed : -speed, amp * std::sin(k * (x[0] - lo[0])) * gy}};
                };
            };
            const Real e_in = internal_energy(s, rho_in, p), e_out = internal_energy(s, rho_out, p);
            add_region<2>(ic, Vec<2>{{lo[0], lo[1]}}, Vec<2>{{hi[0], y1}}, d_out * cell, lattice,
                          rho_out, s.eta, vel(false), [&](const Vec<2> &) { return e_out; });
            add_region<2>(ic, Vec<2>{{lo[0], y1}}, Vec<2>{{hi[0], y2}}, d_in * cell, lattice,
                          rho_in, s.eta, vel(true), [&](const Vec<2> &) { return e_in; });
            add_region<2>(ic, Vec<2>{{lo[0], y2}}, Vec<2>{{hi[0], hi[1]}}, d_out * cell, lattice,
                          rho_out, s.eta, vel(false), [&](const Vec<2> &) { return e_out; });
            // McNally, Lyra & Passy, ApJS 201 (2012) 18: density and v_x ramps
            // q = q_out + (q_in - q_out)/2 exp(-(0.25 Ly - |y'|)/L) outside, mirrored inside,
            // where y' is the distance from the strip's centre line.  The sharp lattices are
            // stretched along y so that each particle keeps its share of the mass (a stretch
            // map, as Phantom's set-ups do); 0 keeps SWIFT's sharp interfaces.
            const Real L = cfg.real("initial.smoothing", 0.0, Bounds::between(0, 0.1));
            if (L > 0) {
                const Real ym = lo[1] + 0.5 * Ly;
                auto ramp = [&](Real y, Real q_out, Real q_in) {
                    const Real d = std::abs(y - ym) - 0.25 * Ly; // < 0 inside the strip
                    const Real half = 0.5 * (q_in - q_out);
                    return d < 0 ? q_in - half * std::exp(d / L) : q_out + half * std::exp(-d / L);
                };
                // Cumulative mass per unit x from lo[1], sharp and smooth, on a fine grid.
                const std::size_t nf = 20000;
                const Real dy = Ly / Real(nf);
                std::vector<Real> f_sharp(nf + 1, 0), f_smooth(nf + 1, 0);
                for (std::size_t k = 0; k < nf; ++k) {
                    const Real y = lo[1] + (Real(k) + 0.5) * dy;
                    const bool inner = y >= y1 && y < y2;
                    f_sharp[k + 1] = f_sharp[k] + dy * (inner ? rho_in : rho_out);
                    f_smooth[k + 1] = f_smooth[k] + dy * ramp(y, rho_out, rho_in);
                }
                for (std::size_t i = 0; i < ic.x.size(); ++i) {
                    const Real t = std::clamp((ic.x[i][1] - lo[1]) / dy, 0.0, Real(nf) - 1e-9);
                    const auto k = std::size_t(t);
                    const Real mass = f_sharp[k] + (t - Real(k)) * (f_sharp[k + 1] - f_sharp[k]);
                    const auto it = std::upper_bound(f_smooth.begin(), f_smooth.end(), mass);
                    const auto j = std::size_t(std::clamp<std::ptrdiff_t>(
                        it - f_smooth.begin() - 1, 0, std::ptrdiff_t(nf) - 1));
                    const Real frac = (mass - f_smooth[j]) / (f_smooth[j + 1] - f_smooth[j]);
                    const Real y = lo[1] + (Real(j) + std::clamp(frac, 0.0, 1.0)) * dy;
                    ic.x[i][1] = std::min(y, std::nextafter(hi[1], lo[1]));
                    const Real rho = ramp(y, rho_out, rho_in);
                    const Real vy = vel(false)(Vec<2>{{ic.x[i][0], y}})[1]; // seed at the new y
                    ic.v[i] = Vec<2>{{ramp(y, -speed, speed), vy}};
                    ic.e[i] = internal_energy(s, rho, p);
                    ic.h[i] = s.eta * std::sqrt(ic.m[i] / rho);
                }
            }
        }
    }
    return make_simulation<D>(std::move(ic), s, kernel, std::move(exact));
}

} // namespace

std::unique_ptr<Simulation> make_sph(io::Config &cfg) {
    const auto dim = cfg.integer("domain.dimension", 1, io::Bounds::between(1, 3));
    switch (dim) {
    case 1:
        return build<1>(cfg);
    case 2:
        return build<2>(cfg);
    default:
        return build<3>(cfg);
    }
}

} // namespace particula::sph
