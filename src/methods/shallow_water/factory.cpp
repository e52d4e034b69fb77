// Reads a shallow-water case: every key through the key table of keys.cpp, validated here.
#include "particula/methods/shallow_water/factory.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>

#include <fmt/format.h>

#include "particula/exact/shallow_water.hpp"
#include "particula/methods/shallow_water/conservative_simulation.hpp"
#include "particula/methods/shallow_water/factory_2d.hpp"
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

/// The initial data of a case, whichever scheme runs it.
struct InitialData {
    std::string kind;
    std::function<Real(Real)> depth, velocity, bed; // bed empty: flat
    ExactSolution exact;
    Real wet_lo = 0, wet_hi = 1;
    bool drop_dry = false; // expression data: particles only where the depth is positive
};

void read_expression_data(io::KeyReader &r, InitialData &d) {
    if (r.has("bathymetry") || d.kind == "lake_at_rest") {
        auto b = r.expression("bathymetry");
        d.bed = [b](Real x) { return b(x); };
    }
    if (d.kind == "expression") {
        auto h = r.expression("initial.depth");
        auto v = r.expression("initial.velocity");
        d.depth = [h](Real x) { return h(x); };
        d.velocity = [v](Real x) { return v(x); };
    } else {
        const Real eta = r.real("initial.surface");
        auto b = d.bed;
        d.depth = [eta, b](Real x) { return std::max(eta - b(x), Real(0)); };
        d.velocity = [](Real) { return 0.0; };
        d.exact = [eta, b](Real x, Real) {
            return exact::ShallowWaterState{std::max(eta - b(x), Real(0)), 0};
        };
    }
    d.drop_dry = true;
}

void read_dam_break(io::Config &cfg, io::KeyReader &r, InitialData &d, Real g, std::size_t count,
                    bool smooth) {
    exact::ShallowWaterState left, right;
    left.depth = r.real("initial.left.depth");
    left.velocity = r.real("initial.left.velocity");
    right.depth = r.real("initial.right.depth");
    right.velocity = r.real("initial.right.velocity");
    if (left.depth == 0 && right.depth == 0)
        cfg.fail("initial.left.depth", "one side of the dam must be wet");
    const Real x0 = r.real("initial.x0");
    if (right.depth == 0) d.wet_hi = x0;
    if (left.depth == 0) d.wet_lo = x0;
    const Real spacing = (d.wet_hi - d.wet_lo) / Real(count);
    // MLS: the step is spread over a few spacings (tanh profile), see initial.smoothing; the
    // conservative scheme starts from the sharp step.
    const Real w = smooth ? spacing * r.real("initial.smoothing") : 0;
    d.depth = [=](Real x) {
        if (w == 0 || left.depth == 0 || right.depth == 0) return x < x0 ? left.depth : right.depth;
        const Real s = 0.5 * (1 - std::tanh((x - x0) / w));
        return right.depth + (left.depth - right.depth) * s;
    };
    d.velocity = [=](Real x) {
        if (w == 0) return x < x0 ? left.velocity : right.velocity;
        const Real s = 0.5 * (1 - std::tanh((x - x0) / w));
        return right.velocity + (left.velocity - right.velocity) * s;
    };
    const exact::ShallowWaterRiemann rp(left, right, g, x0);
    d.exact = [rp](Real x, Real t) { return rp.sample(x, t); };
}

void read_thacker(io::Config &cfg, io::KeyReader &r, InitialData &d, const Options &o) {
    const Real a = r.real("thacker.a");
    const Real h0 = r.real("thacker.h0");
    const Real B = r.real("thacker.amplitude");
    const exact::ThackerBowl tb(a, h0, B, o.gravity);
    d.bed = [tb](Real x) { return tb.bed(x); };
    const auto [sl, sr] = tb.shorelines(0);
    if (sl < o.lo || sr > o.hi)
        cfg.fail("domain.lo", fmt::format("the domain must contain the wet region [{}, {}] of "
                                          "the bowl at t = 0",
                                          sl, sr));
    d.wet_lo = sl;
    d.wet_hi = sr;
    d.depth = [tb](Real x) { return tb.sample(x, 0).depth; };
    d.velocity = [](Real) { return 0.0; };
    d.exact = [tb](Real x, Real t) { return tb.sample(x, t); };
}

void read_initial(io::Config &cfg, io::KeyReader &r, InitialData &d, const Options &o,
                  std::size_t count, bool smooth) {
    d.wet_lo = o.lo;
    d.wet_hi = o.hi;
    if (d.kind == "expression" || d.kind == "lake_at_rest") {
        read_expression_data(r, d);
    } else if (d.kind == "dam_break") {
        read_dam_break(cfg, r, d, o.gravity, count, smooth);
    } else if (d.kind == "simple_wave") {
        auto h = r.expression("initial.depth");
        const Real H = r.real("initial.reference_depth");
        d.depth = [h](Real x) { return h(x); };
        auto dh = [h](Real x) { return h.jet(x)[1]; };
        const exact::SimpleWave sw(d.depth, dh, o.gravity, H);
        d.velocity = [sw](Real x) { return sw.initial_velocity(x); };
        d.exact = [sw](Real x, Real t) { return sw.sample(x, t); };
    } else {
        read_thacker(cfg, r, d, o);
    }
}

std::unique_ptr<Simulation> make_mls(io::Config &cfg, io::KeyReader &r, Options o,
                                     const InitialData &d, std::size_t count) {
    const Real spacing = (d.wet_hi - d.wet_lo) / Real(count);
    read_mls(r, o, spacing);
    o.scheme = r.choice("time.integrator", integrator_names());
    o.cfl = r.real("time.cfl");
    if (r.has("time.dt")) o.dt = r.real("time.dt");
    o.viscosity = r.choice("viscosity.model", viscosity_names());
    o.viscosity_linear = r.real("viscosity.linear");
    o.viscosity_quadratic = r.real("viscosity.quadratic");
    o.riemann_dissipation = r.real("viscosity.riemann");
    o.riemann_tvd = r.boolean("viscosity.riemann_tvd");
    const Real ins = r.real("particles.insert_gap");
    const Real mer = r.real("particles.merge_gap");
    if (ins > 0 && ins < 2 * mer)
        cfg.fail("particles.insert_gap", "must be 0 (off) or at least twice particles.merge_gap");
    o.max_gap = ins * spacing;
    o.min_gap = mer * spacing;

    auto p = uniform_particles(d.wet_lo, d.wet_hi, count, d.depth, d.velocity);
    if (d.drop_dry) {
        InitialParticles q;
        for (std::size_t i = 0; i < p.x.size(); ++i) {
            if (d.bed && !std::isfinite(d.bed(p.x[i])))
                cfg.fail("bathymetry",
                         fmt::format("{} at x = {}: must be finite", d.bed(p.x[i]), p.x[i]));
            if (!std::isfinite(p.h[i]) || p.h[i] < 0)
                cfg.fail(
                    d.kind == "expression" ? "initial.depth" : "initial.surface",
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
            !d.drop_dry              ? "particles.count"
            : d.kind == "expression" ? "initial.depth"
                                     : "initial.surface",
            fmt::format("only {} wet particles; need at least {}", p.x.size(), o.stencil_count));
    std::vector<std::pair<std::string, std::string>> info{
        {"Description", "Lagrangian shallow-water particles with MLS derivatives"},
        {"MLS order", std::to_string(o.fit.order)},
        {"MLS weight", mls::to_string(o.fit.weight.kind)},
        {"Integrator", integrator_names().name(o.scheme)},
        {"Viscosity", viscosity_names().name(o.viscosity)}};
    try {
        Solver solver(o, p.x, p.h, p.u, p.m, d.bed);
        return std::make_unique<ShallowWaterSimulation>(std::move(solver), d.exact, info);
    } catch (const InputError &e) {
        cfg.fail("particles.count", e.what());
    }
}

/// The particles of expression data: the one interval where the volumes are positive.
ConservativeParticles wet_interval(io::Config &cfg, const InitialData &d, ConservativeParticles p) {
    const char *key = d.kind == "lake_at_rest" ? "initial.surface" : "initial.depth";
    if (d.bed)
        for (const Real x : p.X)
            if (!std::isfinite(d.bed(x)))
                cfg.fail("bathymetry", fmt::format("{} at x = {}: must be finite", d.bed(x), x));
    for (std::size_t j = 0; j < p.V.size(); ++j)
        if (!std::isfinite(p.V[j]) || !std::isfinite(p.u[j]) || p.V[j] < 0)
            cfg.fail(key, fmt::format("depth {} at x = {}: must be finite and >= 0",
                                      p.V[j] / (p.X[j + 1] - p.X[j]), p.X[j]));
    std::size_t first = 0, last = p.V.size();
    while (first < last && !(p.V[first] > 0)) ++first;
    while (last > first && !(p.V[last - 1] > 0)) --last;
    for (std::size_t j = first; j < last; ++j)
        if (!(p.V[j] > 0))
            cfg.fail(key, fmt::format("the conservative scheme needs one wet interval; dry at "
                                      "x = {}",
                                      p.X[j]));
    if (last - first < 2) cfg.fail(key, "fewer than 2 wet particles");
    ConservativeParticles q;
    const auto f = std::ptrdiff_t(first), l = std::ptrdiff_t(last);
    q.X.assign(p.X.begin() + f, p.X.begin() + l + 1);
    q.V.assign(p.V.begin() + f, p.V.begin() + l);
    q.u.assign(p.u.begin() + f, p.u.begin() + l);
    return q;
}

std::unique_ptr<Simulation> make_conservative(io::Config &cfg, io::KeyReader &r, const Options &mo,
                                              const InitialData &d, std::size_t count) {
    ConservativeOptions o;
    o.gravity = mo.gravity, o.lo = mo.lo, o.hi = mo.hi, o.boundary = mo.boundary;
    o.cfl = r.real("time.cfl");
    if (r.has("time.dt")) o.dt = r.real("time.dt");
    o.limiter = r.choice("conservative.limiter", limiter_names());
    o.split_front = r.real("conservative.split_front");
    if (o.split_front != 0 && !(o.split_front > 1))
        cfg.fail("conservative.split_front", "must be 0 (off) or exceed 1");
    auto p = conservative_particles(d.wet_lo, d.wet_hi, count, d.depth, d.velocity);
    if (d.drop_dry) p = wet_interval(cfg, d, std::move(p));
    std::vector<std::pair<std::string, std::string>> info{
        {"Description", "Conservative Lagrangian shallow-water particles (volumes, pair forces)"},
        {"Limiter", limiter_names().name(o.limiter)},
        {"Integrator", "ssp-rk2"}};
    try {
        ConservativeSolver solver(o, p.X, p.V, p.u, d.bed);
        return std::make_unique<ConservativeSimulation>(std::move(solver), d.exact, info);
    } catch (const InputError &e) {
        cfg.fail("particles.count", e.what());
    }
}

} // namespace

std::unique_ptr<Simulation> make_shallow_water(io::Config &cfg) {
    io::KeyReader r(cfg, keys());
    Options o;
    o.gravity = r.real("physics.gravity");
    const Scheme scheme = r.choice("shallow_water.scheme", scheme_names());
    const bool plane = r.integer("domain.dimension") == 2;
    if (plane && scheme == Scheme::mls)
        cfg.fail("shallow_water.scheme", "2D runs (domain.dimension = 2) use the conservative "
                                         "scheme");
    InitialData d;
    d.kind = r.choice("initial.kind");
    o.lo = r.real("domain.lo");
    o.hi = r.real("domain.hi");
    if (!(o.hi > o.lo)) cfg.fail("domain.hi", fmt::format("must exceed domain.lo = {}", o.lo));
    o.boundary = r.choice("domain.boundary", boundary_names());
    const auto count = std::size_t(r.integer("particles.count"));
    if (plane)
        return make_shallow_water_2d(cfg, r, {o.gravity, o.lo, o.hi, o.boundary, count, d.kind});
    read_initial(cfg, r, d, o, count, scheme == Scheme::mls);
    return scheme == Scheme::mls ? make_mls(cfg, r, o, d, count)
                                 : make_conservative(cfg, r, o, d, count);
}

} // namespace particula::shallow_water
