// Reads a shallow-water case: every key through the Config getters, validated here.
#include "particula/methods/shallow_water/factory.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "particula/exact/shallow_water.hpp"
#include "particula/methods/shallow_water/simulation.hpp"
#include "particula/methods/shallow_water/solver.hpp"

namespace particula::shallow_water {

namespace {

using io::Bounds;

void read_mls(io::Config &cfg, Options &o, Real spacing) {
    o.fit.order = int(cfg.integer("mls.order", 2, Bounds::between(1, 3)));
    const std::string wname = cfg.choice("mls.weight", mls::weight_kind_names(), "wendland_c2");
    o.fit.weight.kind = mls::weight_kind_from_name(wname);
    switch (o.fit.weight.kind) {
    case mls::WeightKind::inverse_power:
        o.fit.weight.alpha = cfg.real("mls.alpha", 2, Bounds::between(0, 10));
        o.fit.weight.epsilon = cfg.real("mls.epsilon", 0.1, Bounds::between(1e-6, 10));
        break;
    case mls::WeightKind::exponential:
        o.fit.weight.alpha = cfg.real("mls.alpha", 2, Bounds::between(0, 50));
        break;
    case mls::WeightKind::gaussian:
        o.fit.weight.alpha = cfg.real("mls.alpha", 6.25, Bounds::between(0, 100));
        break;
    case mls::WeightKind::wendland_c2:
        break;
    }
    o.fit.max_condition = cfg.real("mls.max_condition", 1e8, Bounds::between(10, 1e14));
    const int np = mls::basis_size(1, o.fit.order);
    o.stencil_count =
        std::size_t(cfg.integer("mls.count", 2 * np + 1, Bounds::between(np + 1, 64)));
    o.radius_factor = cfg.real("mls.radius_factor", 1.5, Bounds::between(1.01, 10));
    const std::string mode = cfg.choice("mls.neighbours", {"nearest", "radius"}, "nearest");
    o.neighbours = mode == "nearest" ? NeighbourMode::nearest : NeighbourMode::radius;
    if (o.neighbours == NeighbourMode::radius)
        o.radius = spacing * cfg.real("mls.radius", 3.5, Bounds::between(0.5, 100));
}

} // namespace

std::unique_ptr<Simulation> make_shallow_water(io::Config &cfg) {
    Options o;
    o.gravity = cfg.real("physics.gravity", 9.81, Bounds::positive());
    const Real g = o.gravity;
    const std::string kind = cfg.choice(
        "initial.kind", {"expression", "lake_at_rest", "dam_break", "simple_wave", "thacker"},
        "expression");

    // Domain: the Thacker bowl has its own natural default.
    const Real lo_def = kind == "thacker" ? -2.0 : 0.0, hi_def = kind == "thacker" ? 2.0 : 1.0;
    o.lo = cfg.real("domain.lo", lo_def);
    o.hi = cfg.real("domain.hi", hi_def);
    if (!(o.hi > o.lo)) cfg.fail("domain.hi", fmt::format("must exceed domain.lo = {}", o.lo));
    const std::string bdef = kind == "simple_wave" ? "periodic"
                             : kind == "thacker"   ? "open"
                                                   : "wall";
    const std::string bname = cfg.choice("domain.boundary", {"periodic", "wall", "open"}, bdef);
    o.boundary = bname == "periodic" ? Boundary::periodic
                 : bname == "wall"   ? Boundary::wall
                                     : Boundary::open;
    const auto count = std::size_t(cfg.integer("particles.count", 200, Bounds::between(8, 1e8)));

    std::function<Real(Real)> depth, velocity, bed;
    ExactSolution exact;
    Real wet_lo = o.lo, wet_hi = o.hi;
    bool has_bed = false;
    bool drop_dry = false; // expression data: particles only where the depth is positive

    if (kind == "expression" || kind == "lake_at_rest") {
        if (cfg.has("bathymetry") || kind == "lake_at_rest") {
            auto b = cfg.expression("bathymetry", {"x"}, "0");
            bed = [b](Real x) { return b(x); };
            has_bed = true;
        }
        if (kind == "expression") {
            auto d = cfg.expression("initial.depth", {"x"});
            auto v = cfg.expression("initial.velocity", {"x"}, "0");
            depth = [d](Real x) { return d(x); };
            velocity = [v](Real x) { return v(x); };
        } else {
            const Real eta = cfg.real("initial.surface", 1.0);
            auto b = bed;
            depth = [eta, b](Real x) { return std::max(eta - b(x), Real(0)); };
            velocity = [](Real) { return 0.0; };
            exact = [eta, b](Real x, Real) {
                return exact::ShallowWaterState{std::max(eta - b(x), Real(0)), 0};
            };
        }
        drop_dry = true;
    } else if (kind == "dam_break") {
        exact::ShallowWaterState left, right;
        left.depth = cfg.real("initial.left.depth", std::nullopt, Bounds::non_negative());
        left.velocity = cfg.real("initial.left.velocity", 0.0);
        right.depth = cfg.real("initial.right.depth", std::nullopt, Bounds::non_negative());
        right.velocity = cfg.real("initial.right.velocity", 0.0);
        if (left.depth == 0 && right.depth == 0)
            cfg.fail("initial.left.depth", "one side of the dam must be wet");
        const Real x0 = cfg.real("initial.x0", 0.5 * (o.lo + o.hi), Bounds{o.lo, o.hi, true, true});
        if (right.depth == 0) wet_hi = x0;
        if (left.depth == 0) wet_lo = x0;
        const Real spacing = (wet_hi - wet_lo) / Real(count);
        // The particle depth is a label carried along (h' = -h u_x): a jump between two
        // particles never heals, so the step is spread over a few spacings (tanh profile).
        const Real w =
            spacing * cfg.real("initial.smoothing", left.depth > 0 && right.depth > 0 ? 1.0 : 0.0,
                               Bounds::non_negative());
        depth = [=](Real x) {
            if (w == 0 || left.depth == 0 || right.depth == 0)
                return x < x0 ? left.depth : right.depth;
            const Real s = 0.5 * (1 - std::tanh((x - x0) / w));
            return right.depth + (left.depth - right.depth) * s;
        };
        velocity = [=](Real x) {
            if (w == 0) return x < x0 ? left.velocity : right.velocity;
            const Real s = 0.5 * (1 - std::tanh((x - x0) / w));
            return right.velocity + (left.velocity - right.velocity) * s;
        };
        const exact::ShallowWaterRiemann rp(left, right, g, x0);
        exact = [rp](Real x, Real t) { return rp.sample(x, t); };
    } else if (kind == "simple_wave") {
        auto d = cfg.expression("initial.depth", {"x"});
        const Real H = cfg.real("initial.reference_depth", 1.0, Bounds::positive());
        depth = [d](Real x) { return d(x); };
        auto dd = [d](Real x) { return d.jet(x)[1]; };
        const exact::SimpleWave sw(depth, dd, g, H);
        velocity = [sw](Real x) { return sw.initial_velocity(x); };
        exact = [sw](Real x, Real t) { return sw.sample(x, t); };
    } else { // thacker
        const Real a = cfg.real("thacker.a", 1.0, Bounds::positive());
        const Real h0 = cfg.real("thacker.h0", 0.5, Bounds::positive());
        const Real B = cfg.real("thacker.amplitude", 0.5);
        const exact::ThackerBowl tb(a, h0, B, g);
        bed = [tb](Real x) { return tb.bed(x); };
        has_bed = true;
        const auto [sl, sr] = tb.shorelines(0);
        if (sl < o.lo || sr > o.hi)
            cfg.fail("domain.lo", fmt::format("the domain must contain the wet region [{}, {}] of "
                                              "the bowl at t = 0",
                                              sl, sr));
        wet_lo = sl;
        wet_hi = sr;
        depth = [tb](Real x) { return tb.sample(x, 0).depth; };
        velocity = [](Real) { return 0.0; };
        exact = [tb](Real x, Real t) { return tb.sample(x, t); };
    }

    const Real spacing = (wet_hi - wet_lo) / Real(count);
    read_mls(cfg, o, spacing);
    const std::string integ = cfg.choice("time.integrator", {"rk4", "rk2"}, "rk4");
    o.scheme = integ == "rk4" ? integrators::Scheme::rk4 : integrators::Scheme::rk2_heun;
    o.cfl = cfg.real("time.cfl", 0.4, Bounds{0, 2, true, false});
    if (cfg.has("time.dt")) o.dt = cfg.real("time.dt", std::nullopt, Bounds::positive());
    const std::string visc = cfg.choice("viscosity.model", {"none", "von_neumann_richtmyer"},
                                        kind == "dam_break" ? "von_neumann_richtmyer" : "none");
    o.viscosity = visc != "none";
    if (o.viscosity) {
        o.viscosity_linear = cfg.real("viscosity.linear", 0.5, Bounds::between(0, 10));
        o.viscosity_quadratic = cfg.real("viscosity.quadratic", 1.0, Bounds::between(0, 10));
    }
    const Real ins =
        cfg.real("particles.insert_gap", kind == "dam_break" ? 2.5 : 0.0, Bounds::non_negative());
    const Real mer =
        cfg.real("particles.merge_gap", kind == "dam_break" ? 0.2 : 0.0, Bounds::non_negative());
    if (ins > 0 && ins < 2 * mer)
        cfg.fail("particles.insert_gap", "must be 0 (off) or at least twice particles.merge_gap");
    o.max_gap = ins * spacing;
    o.min_gap = mer * spacing;

    auto p = uniform_particles(wet_lo, wet_hi, count, depth, velocity);
    if (drop_dry) {
        InitialParticles q;
        for (std::size_t i = 0; i < p.x.size(); ++i) {
            if (!std::isfinite(p.h[i]) || p.h[i] < 0)
                cfg.fail(
                    kind == "expression" ? "initial.depth" : "initial.surface",
                    fmt::format("depth {} at x = {}: must be finite and >= 0", p.h[i], p.x[i]));
            if (p.h[i] == 0) continue;
            q.x.push_back(p.x[i]), q.h.push_back(p.h[i]), q.u.push_back(p.u[i]);
            q.m.push_back(p.m[i]);
        }
        p = std::move(q);
    }
    if (p.x.size() < o.stencil_count)
        cfg.fail("particles.count", fmt::format("only {} wet particles; need at least {}",
                                                p.x.size(), o.stencil_count));
    std::vector<std::pair<std::string, std::string>> info{
        {"Description", "Lagrangian shallow-water particles with MLS derivatives"},
        {"MLS order", std::to_string(o.fit.order)},
        {"MLS weight", mls::to_string(o.fit.weight.kind)},
        {"Integrator", integ},
        {"Viscosity", visc}};
    try {
        Solver solver(o, p.x, p.h, p.u, p.m, has_bed ? bed : std::function<Real(Real)>{});
        return std::make_unique<ShallowWaterSimulation>(std::move(solver), exact, info);
    } catch (const InputError &e) {
        cfg.fail("particles.count", e.what());
    }
}

} // namespace particula::shallow_water
