// Reads a shallow-water case: every key through the key table of keys.cpp, validated here.
#include "particula/methods/shallow_water/factory.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "particula/exact/shallow_water.hpp"
#include "particula/methods/shallow_water/keys.hpp"
#include "particula/methods/shallow_water/simulation.hpp"
#include "particula/methods/shallow_water/solver.hpp"

namespace particula::shallow_water {

namespace {

void read_mls(io::KeyReader &r, Options &o, Real spacing) {
    o.fit.order = int(r.integer("mls.order"));
    o.fit.weight.kind = mls::weight_kind_from_name(r.choice("mls.weight"));
    if (o.fit.weight.kind != mls::WeightKind::wendland_c2) o.fit.weight.alpha = r.real("mls.alpha");
    if (o.fit.weight.kind == mls::WeightKind::inverse_power)
        o.fit.weight.epsilon = r.real("mls.epsilon");
    o.fit.max_condition = r.real("mls.max_condition");
    o.stencil_count = std::size_t(r.integer("mls.count"));
    o.radius_factor = r.real("mls.radius_factor");
    o.neighbours = r.choice("mls.neighbours", neighbour_names());
    if (o.neighbours == NeighbourMode::radius) o.radius = spacing * r.real("mls.radius");
}

} // namespace

std::unique_ptr<Simulation> make_shallow_water(io::Config &cfg) {
    io::KeyReader r(cfg, keys());
    Options o;
    o.gravity = r.real("physics.gravity");
    const Real g = o.gravity;
    const std::string kind = r.choice("initial.kind");
    o.lo = r.real("domain.lo");
    o.hi = r.real("domain.hi");
    if (!(o.hi > o.lo)) cfg.fail("domain.hi", fmt::format("must exceed domain.lo = {}", o.lo));
    o.boundary = r.choice("domain.boundary", boundary_names());
    const auto count = std::size_t(r.integer("particles.count"));

    std::function<Real(Real)> depth, velocity, bed;
    ExactSolution exact;
    Real wet_lo = o.lo, wet_hi = o.hi;
    bool has_bed = false;
    bool drop_dry = false; // expression data: particles only where the depth is positive

    if (kind == "expression" || kind == "lake_at_rest") {
        if (r.has("bathymetry") || kind == "lake_at_rest") {
            auto b = r.expression("bathymetry");
            bed = [b](Real x) { return b(x); };
            has_bed = true;
        }
        if (kind == "expression") {
            auto d = r.expression("initial.depth");
            auto v = r.expression("initial.velocity");
            depth = [d](Real x) { return d(x); };
            velocity = [v](Real x) { return v(x); };
        } else {
            const Real eta = r.real("initial.surface");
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
        left.depth = r.real("initial.left.depth");
        left.velocity = r.real("initial.left.velocity");
        right.depth = r.real("initial.right.depth");
        right.velocity = r.real("initial.right.velocity");
        if (left.depth == 0 && right.depth == 0)
            cfg.fail("initial.left.depth", "one side of the dam must be wet");
        const Real x0 = r.real("initial.x0");
        if (right.depth == 0) wet_hi = x0;
        if (left.depth == 0) wet_lo = x0;
        const Real spacing = (wet_hi - wet_lo) / Real(count);
        // The step is spread over a few spacings (tanh profile): see initial.smoothing.
        const Real w = spacing * r.real("initial.smoothing");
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
        auto d = r.expression("initial.depth");
        const Real H = r.real("initial.reference_depth");
        depth = [d](Real x) { return d(x); };
        auto dd = [d](Real x) { return d.jet(x)[1]; };
        const exact::SimpleWave sw(depth, dd, g, H);
        velocity = [sw](Real x) { return sw.initial_velocity(x); };
        exact = [sw](Real x, Real t) { return sw.sample(x, t); };
    } else { // thacker
        const Real a = r.real("thacker.a");
        const Real h0 = r.real("thacker.h0");
        const Real B = r.real("thacker.amplitude");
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
    read_mls(r, o, spacing);
    o.scheme = r.choice("time.integrator", integrator_names());
    o.cfl = r.real("time.cfl");
    if (r.has("time.dt")) o.dt = r.real("time.dt");
    o.viscosity = r.choice("viscosity.model", viscosity_names());
    o.viscosity_linear = r.real("viscosity.linear");
    o.viscosity_quadratic = r.real("viscosity.quadratic");
    const Real ins = r.real("particles.insert_gap");
    const Real mer = r.real("particles.merge_gap");
    if (ins > 0 && ins < 2 * mer)
        cfg.fail("particles.insert_gap", "must be 0 (off) or at least twice particles.merge_gap");
    o.max_gap = ins * spacing;
    o.min_gap = mer * spacing;

    auto p = uniform_particles(wet_lo, wet_hi, count, depth, velocity);
    if (drop_dry) {
        InitialParticles q;
        for (std::size_t i = 0; i < p.x.size(); ++i) {
            if (has_bed && !std::isfinite(bed(p.x[i])))
                cfg.fail("bathymetry",
                         fmt::format("{} at x = {}: must be finite", bed(p.x[i]), p.x[i]));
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
        // Where dry particles were dropped, the depth decides how many stay wet.
        cfg.fail(
            !drop_dry              ? "particles.count"
            : kind == "expression" ? "initial.depth"
                                   : "initial.surface",
            fmt::format("only {} wet particles; need at least {}", p.x.size(), o.stencil_count));
    std::vector<std::pair<std::string, std::string>> info{
        {"Description", "Lagrangian shallow-water particles with MLS derivatives"},
        {"MLS order", std::to_string(o.fit.order)},
        {"MLS weight", mls::to_string(o.fit.weight.kind)},
        {"Integrator", integrator_names().name(o.scheme)},
        {"Viscosity", viscosity_names().name(o.viscosity)}};
    try {
        Solver solver(o, p.x, p.h, p.u, p.m, has_bed ? bed : std::function<Real(Real)>{});
        return std::make_unique<ShallowWaterSimulation>(std::move(solver), exact, info);
    } catch (const InputError &e) {
        cfg.fail("particles.count", e.what());
    }
}

} // namespace particula::shallow_water
