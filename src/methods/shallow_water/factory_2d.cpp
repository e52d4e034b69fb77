// Reads a 2D shallow-water case (domain.dimension = 2): the plane, the lattice of particles and
// the initial data, with the exact or reference solution where one is known.
#include "particula/methods/shallow_water/factory_2d.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "particula/exact/shallow_water.hpp"
#include "particula/exact/shallow_water_2d.hpp"
#include "particula/methods/shallow_water/keys.hpp"
#include "particula/methods/shallow_water/simulation_2d.hpp"

namespace particula::shallow_water {

namespace {

using Field2 = std::function<Real(Real, Real)>;

/// The initial data of a 2D case.
struct Data2D {
    Field2 depth, u, v, bed; // bed empty: flat
    ExactSolution2D exact;
};

Field2 field(io::KeyReader &r, const char *key) {
    auto e = r.expression(key);
    return [e](Real x, Real y) {
        const Real xy[2] = {x, y};
        return e(std::span<const Real>(xy, 2));
    };
}

Field2 constant(Real c) {
    return [c](Real, Real) { return c; };
}

void read_expression_2d(io::KeyReader &r, const std::string &kind, Data2D &d) {
    if (r.has("bathymetry") || kind == "lake_at_rest") d.bed = field(r, "bathymetry");
    if (kind == "expression") {
        d.depth = field(r, "initial.depth");
        d.u = field(r, "initial.velocity");
        d.v = field(r, "initial.velocity_y");
        return;
    }
    const Real eta = r.real("initial.surface");
    auto b = d.bed;
    d.depth = [eta, b](Real x, Real y) { return std::max(eta - b(x, y), Real(0)); };
    d.u = d.v = constant(0);
    d.exact.sample = [eta, b](Real x, Real y, Real) {
        return exact::ShallowWaterState2D{std::max(eta - b(x, y), Real(0)), 0, 0};
    };
}

/// The radius profile of the radial reference at time t (r, depth, v) for the plots.
Curve radial_curve(const exact::RadialDamBreak &ref, Real r_max, Real t) {
    Curve c{"exact", Table({"r", "depth", "v"})};
    const int samples = 2001;
    for (int k = 0; k < samples; ++k) {
        const Real r = r_max * Real(k) / (samples - 1);
        const auto e = ref.sample(r, t);
        c.table.add_row({r, e.depth, e.velocity});
    }
    return c;
}

void read_dam_break_2d(io::Config &cfg, io::KeyReader &r, const Options2D &o, Data2D &d) {
    const Real hl = r.real("initial.left.depth"), hr = r.real("initial.right.depth");
    const Real ul = r.real("initial.left.velocity"), ur = r.real("initial.right.velocity");
    if (hl == 0 && hr == 0) cfg.fail("initial.left.depth", "one side of the dam must be wet");
    const Real x0 = r.real("initial.x0");
    if (r.choice("initial.dam") == "line") {
        d.depth = [=](Real x, Real) { return x < x0 ? hl : hr; };
        d.u = [=](Real x, Real) { return x < x0 ? ul : ur; };
        d.v = constant(0);
        const exact::ShallowWaterRiemann rp({hl, ul}, {hr, ur}, o.gravity, x0);
        d.exact.sample = [rp](Real x, Real, Real t) {
            const auto e = rp.sample(x, t);
            return exact::ShallowWaterState2D{e.depth, e.velocity, 0};
        };
        const Real lo = o.lo[0], hi = o.hi[0];
        d.exact.curve = [rp, lo, hi](Real t) {
            return exact_curve([rp](Real x, Real s) { return rp.sample(x, s); }, lo, hi, t);
        };
        return;
    }
    const Real y0 = r.real("initial.y0"), R = r.real("initial.radius");
    if (ul != 0 || ur != 0)
        cfg.fail("initial.left.velocity", "a circular dam holds water at rest (velocities 0)");
    if (hl == 0 || hr == 0)
        cfg.fail("initial.right.depth", "the circular dam break needs water on both sides");
    d.depth = [=](Real x, Real y) { return std::hypot(x - x0, y - y0) < R ? hl : hr; };
    d.u = d.v = constant(0);
    Real r_max = 0;
    for (const Real x : {o.lo[0], o.hi[0]})
        for (const Real y : {o.lo[1], o.hi[1]}) r_max = std::max(r_max, std::hypot(x - x0, y - y0));
    if (!(R < r_max)) cfg.fail("initial.radius", "the dam must lie inside the domain");
    const exact::RadialDamBreak ref(R, hl, hr, o.gravity, r_max);
    d.exact.sample = [=](Real x, Real y, Real t) {
        const Real dx = x - x0, dy = y - y0, rr = std::hypot(dx, dy);
        const auto e = ref.sample(rr, t);
        const Real s = rr > 0 ? e.velocity / rr : 0;
        return exact::ShallowWaterState2D{e.depth, s * dx, s * dy};
    };
    d.exact.curve = [ref, r_max](Real t) { return radial_curve(ref, r_max, t); };
}

void read_thacker_2d(io::Config &cfg, io::KeyReader &r, const Options2D &o, Data2D &d) {
    const exact::ThackerPlanar2D tb(r.real("thacker.a"), r.real("thacker.h0"),
                                    r.real("thacker.amplitude"), o.gravity);
    const Real reach = r.real("thacker.a") + std::abs(r.real("thacker.amplitude"));
    if (o.lo[0] > -reach || o.hi[0] < reach || o.lo[1] > -reach || o.hi[1] < reach)
        cfg.fail("domain.lo", fmt::format("the domain must contain the disc of radius {} (a + "
                                          "|amplitude|) around the origin, where the water "
                                          "moves",
                                          reach));
    d.bed = [tb](Real x, Real y) { return tb.bed(x, y); };
    d.depth = [tb](Real x, Real y) { return tb.sample(x, y, 0).depth; };
    d.u = [tb](Real x, Real y) { return tb.sample(x, y, 0).u; };
    d.v = [tb](Real x, Real y) { return tb.sample(x, y, 0).v; };
    d.exact.sample = [tb](Real x, Real y, Real t) { return tb.sample(x, y, t); };
}

Options2D read_options(io::Config &cfg, io::KeyReader &r, const Plane &p) {
    Options2D o;
    o.gravity = p.gravity;
    o.lo = {p.lo, r.real("domain.ylo")};
    o.hi = {p.hi, r.real("domain.yhi")};
    if (!(o.hi[1] > o.lo[1]))
        cfg.fail("domain.yhi", fmt::format("must exceed domain.ylo = {}", o.lo[1]));
    o.boundary = {p.boundary, r.choice("domain.boundary_y", boundary_names())};
    o.cfl = r.real("time.cfl");
    if (r.has("time.dt")) o.dt = r.real("time.dt");
    o.eta = r.real("conservative.eta");
    o.correct_gradients = r.boolean("conservative.gradient_correction");
    o.dissipation = r.choice("conservative.dissipation", dissipation_2d_names());
    o.alpha = r.real("conservative.alpha");
    o.beta = r.real("conservative.beta");
    o.spacing = (p.hi - p.lo) / Real(p.count);
    return o;
}

} // namespace

std::unique_ptr<Simulation> make_shallow_water_2d(io::Config &cfg, io::KeyReader &r,
                                                  const Plane &p) {
    if (p.kind == "simple_wave")
        cfg.fail("initial.kind", "simple_wave is a 1D case (domain.dimension = 1)");
    Options2D o = read_options(cfg, r, p);
    Data2D d;
    if (p.kind == "dam_break")
        read_dam_break_2d(cfg, r, o, d);
    else if (p.kind == "thacker")
        read_thacker_2d(cfg, r, o, d);
    else
        read_expression_2d(r, p.kind, d);
    // The lattice: cell centres of nx by ny cells (nearly square) over the plane.
    const std::size_t nx = p.count;
    const auto ny = std::size_t(std::max(1.0, std::round((o.hi[1] - o.lo[1]) / o.spacing)));
    const Real dx = (o.hi[0] - o.lo[0]) / Real(nx), dy = (o.hi[1] - o.lo[1]) / Real(ny);
    if (nx * ny > std::size_t(1e8)) cfg.fail("particles.count", "more than 1e8 particles");
    std::vector<Vec2> x, v;
    std::vector<Real> h;
    const char *key = p.kind == "expression" ? "initial.depth" : "initial.surface";
    // Beyond an open side a buffer of lattice columns with the initial data, wide enough that
    // the columns within a kernel's reach of the side have full neighbourhoods themselves.
    const auto nb = std::ptrdiff_t(std::ceil(4 * o.eta)) + 1;
    const std::ptrdiff_t bx = o.boundary[0] == Boundary::open ? nb : 0;
    const std::ptrdiff_t by = o.boundary[1] == Boundary::open ? nb : 0;
    o.buffer = Real(nb) * std::max(dx, dy);
    for (std::ptrdiff_t j = -by; j < std::ptrdiff_t(ny) + by; ++j)
        for (std::ptrdiff_t i = -bx; i < std::ptrdiff_t(nx) + bx; ++i) {
            const Real px = o.lo[0] + (Real(i) + 0.5) * dx, py = o.lo[1] + (Real(j) + 0.5) * dy;
            if (d.bed && !std::isfinite(d.bed(px, py)))
                cfg.fail("bathymetry",
                         fmt::format("{} at ({}, {}): must be finite", d.bed(px, py), px, py));
            const Real h0 = d.depth(px, py);
            if (!std::isfinite(h0) || h0 < 0)
                cfg.fail(key,
                         fmt::format("depth {} at ({}, {}): must be finite and >= 0", h0, px, py));
            if (h0 == 0) continue;
            x.push_back({px, py});
            h.push_back(h0);
            v.push_back({d.u(px, py), d.v(px, py)});
        }
    SchemeInfo info{{"Description", "Conservative 2D shallow-water particles (kernel-sum depth, "
                                    "pair forces)"},
                    {"Kernel", "wendland_c2"},
                    {"Integrator", "leapfrog (kick-drift-kick)"}};
    try {
        ConservativeSolver2D solver(o, std::move(x), h, std::move(v), d.bed);
        return std::make_unique<ConservativeSimulation2D>(std::move(solver), d.exact, info);
    } catch (const InputError &e) {
        cfg.fail("particles.count", e.what());
    }
}

} // namespace particula::shallow_water
