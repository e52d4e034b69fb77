#include "particula/problems/scalar_problem.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace particula::problems {

namespace {

using exact::ScalarBoundary;
using io::Bounds;
using io::Key;
using io::KeyValue;
using io::KeyValues;

const io::EnumNames<ScalarBoundary> &boundary_names() {
    static const io::EnumNames<ScalarBoundary> names{{ScalarBoundary::open, "open"},
                                                     {ScalarBoundary::outflow, "outflow"},
                                                     {ScalarBoundary::inflow, "inflow"}};
    return names;
}

std::optional<KeyValue> mid_domain(const KeyValues &v) {
    return Real(0.5) * (v.real("domain.xmin") + v.real("domain.xmax"));
}

Bounds inside_domain(const KeyValues &v) {
    return Bounds{v.real("domain.xmin"), v.real("domain.xmax"), true, true};
}

/// equation.flux, then one key equation.<parameter> for every built-in flux with a parameter
/// (from flux::AllFluxes, so that a new flux brings its key).
std::vector<Key> equation_keys() {
    std::string names;
    for (const auto &n : flux::Flux::names()) names += (names.empty() ? "" : ", ") + n;
    std::vector<Key> keys{
        Key::string("equation.flux", "burgers")
            .doc("f(u): " + names + " (docs/methods/conservation_law.md), or an expression in u")};
    flux::AllFluxes::for_each([&](auto type) {
        using F = typename decltype(type)::type;
        if constexpr (requires { F::parameter; })
            keys.push_back(
                Key::real("equation." + std::string(F::parameter), F::default_parameter,
                          Bounds::positive())
                    .doc(std::string(F::name) + " flux parameter " + std::string(F::parameter))
                    .used_when("equation.flux", {std::string(F::name)}));
    });
    return keys;
}

} // namespace

const io::KeyTable &scalar_problem_keys() {
    static const io::KeyTable table("scalar_problem", [] {
        std::vector<Key> keys = equation_keys();
        for (auto &k : std::vector<Key>{
                 Key::real("domain.xmin", std::nullopt).doc("left end").example_value(Real(0)),
                 Key::real("domain.xmax", std::nullopt)
                     .doc("right end, > domain.xmin")
                     .example_value(Real(1)),
                 Key::boolean("domain.periodic", false).doc("periodic boundaries"),
                 Key::choice("domain.left", boundary_names(), ScalarBoundary::open)
                     .doc("left boundary: open (entering characteristics carry the initial value), "
                          "outflow or inflow")
                     .used_when("domain.periodic", {"false"}),
                 Key::choice("domain.right", boundary_names(), ScalarBoundary::open)
                     .doc("right boundary, as domain.left")
                     .used_when("domain.periodic", {"false"}),
                 Key::real("domain.left_value", std::nullopt)
                     .default_from_data("the initial data at domain.xmin")
                     .doc("inflow value at the left end")
                     .used_when("domain.periodic", {"false"})
                     .used_when("domain.left", {"inflow"}),
                 Key::real("domain.right_value", std::nullopt)
                     .default_from_data("the initial data at domain.xmax")
                     .doc("inflow value at the right end")
                     .used_when("domain.periodic", {"false"})
                     .used_when("domain.right", {"inflow"}),
                 Key::choice("initial.kind", {"expression", "riemann", "piecewise_linear"},
                             "expression")
                     .doc("initial data: an expression u0(x), a Riemann problem, or "
                          "piecewise-linear data through initial.points"),
                 Key::reals("initial.points", std::nullopt)
                     .doc("vertices [[x0, u0], [x1, u1], ...] with x increasing inside the "
                          "domain (two at one x: a jump; constant beyond the first and last; "
                          "a flat list x0, u0, x1, u1, ... reads the same)")
                     .used_when("initial.kind", {"piecewise_linear"})
                     .example_value(std::vector<Real>{0, 0, 0.5, 1, 1, 0}),
                 Key::expression("initial.u", {"x"}, std::nullopt)
                     .doc("u0(x)")
                     .used_when("initial.kind", {"expression"})
                     .example_value(std::string("exp(-50*(x - 0.4)^2)")),
                 Key::reals("initial.jumps", std::vector<Real>{})
                     .doc("the discontinuities of initial.u, inside the domain")
                     .used_when("initial.kind", {"expression"}),
                 Key::real("initial.left", std::nullopt)
                     .doc("u left of initial.x0")
                     .used_when("initial.kind", {"riemann"})
                     .example_value(Real(1)),
                 Key::real("initial.right", std::nullopt)
                     .doc("u right of initial.x0")
                     .used_when("initial.kind", {"riemann"})
                     .example_value(Real(0)),
                 Key::real("initial.x0", std::nullopt)
                     .default_by(mid_domain, "mid-domain")
                     .bounds_by(inside_domain, "inside (domain.xmin, domain.xmax)")
                     .doc("position of the jump")
                     .used_when("initial.kind", {"riemann"}),
                 Key::choice("exact.kind", {"auto", "riemann", "lax_oleinik", "none"}, "auto")
                     .doc("exact solution compared with: auto picks riemann or lax_oleinik where "
                          "they apply"),
             })
            keys.push_back(std::move(k));
        return keys;
    }());
    return table;
}

namespace {

using exact::ScalarProblem;

void read_equation_and_domain(io::KeyReader &r, ScalarProblem &p) {
    const std::string spec = r.string("equation.flux");
    try {
        const auto parameter = flux::Flux::parameter(spec);
        p.flux =
            parameter
                ? flux::Flux::from_spec(spec, r.real("equation." + std::string(parameter->name)))
                : flux::Flux::from_spec(spec);
    } catch (const InputError &e) {
        r.fail("equation.flux", e.what());
    }
    p.xmin = r.real("domain.xmin");
    p.xmax = r.real("domain.xmax");
    if (!(p.xmax > p.xmin))
        r.fail("domain.xmax", fmt::format("must be greater than domain.xmin = {}", p.xmin));
    if (r.boolean("domain.periodic")) {
        p.left = p.right = ScalarBoundary::periodic;
    } else {
        p.left = r.choice("domain.left", boundary_names());
        p.right = r.choice("domain.right", boundary_names());
    }
}

void read_expression_data(io::KeyReader &r, ScalarProblem &p, std::function<Real(Real)> wrap) {
    const expr::Expression e = r.expression("initial.u");
    p.u0 = [e, wrap](Real x) { return e(wrap(x)); };
    p.jumps = r.reals("initial.jumps");
    std::sort(p.jumps.begin(), p.jumps.end());
    for (Real j : p.jumps)
        if (!(j > p.xmin && j < p.xmax))
            r.fail("initial.jumps",
                   fmt::format("jump at x = {} is not inside ({}, {})", j, p.xmin, p.xmax));
    p.u_min = std::numeric_limits<Real>::infinity();
    p.u_max = -p.u_min;
    auto see = [&](Real x, Real v) {
        if (!std::isfinite(v))
            r.fail("initial.u", fmt::format("is not finite at x = {} (value {})", x, v));
        p.u_min = std::min(p.u_min, v);
        p.u_max = std::max(p.u_max, v);
    };
    const int n = 4096;
    for (int k = 0; k <= n; ++k) {
        const Real x = p.xmin + p.length() * Real(k) / n;
        see(x, p.u0(x));
    }
    for (Real j : p.jumps) {
        see(j, p.left_limit(j));
        see(j, p.right_limit(j));
    }
}

void read_piecewise_data(io::KeyReader &r, ScalarProblem &p, std::function<Real(Real)> wrap) {
    const std::vector<Real> v = r.reals("initial.points");
    if (v.size() % 2 != 0 || v.size() < 4)
        r.fail("initial.points",
               fmt::format("needs pairs [x, u], two or more (got {} numbers)", v.size()));
    std::vector<std::pair<Real, Real>> pts;
    for (std::size_t k = 0; k < v.size(); k += 2) {
        const Real x = v[k], u = v[k + 1];
        if (!(x >= p.xmin && x <= p.xmax))
            r.fail("initial.points",
                   fmt::format("point x = {} is not inside [{}, {}]", x, p.xmin, p.xmax));
        if (!pts.empty() && x < pts.back().first)
            r.fail("initial.points",
                   fmt::format("x must increase: {} after {}", x, pts.back().first));
        if (pts.size() >= 2 && pts[pts.size() - 2].first == x)
            r.fail("initial.points", fmt::format("three points at x = {}", x));
        pts.emplace_back(x, u);
    }
    if (pts.front().first > p.xmin) pts.insert(pts.begin(), {p.xmin, pts.front().second});
    if (pts.back().first < p.xmax) pts.emplace_back(p.xmax, pts.back().second);
    p.u_min = p.u_max = pts.front().second;
    for (std::size_t k = 0; k < pts.size(); ++k) {
        p.u_min = std::min(p.u_min, pts[k].second);
        p.u_max = std::max(p.u_max, pts[k].second);
        const Real x = pts[k].first;
        if (x <= p.xmin || x >= p.xmax) continue;
        if (k + 1 < pts.size() && pts[k + 1].first == x)
            p.jumps.push_back(x);
        else if (pts[k - 1].first != x)
            p.kinks.push_back(x);
    }
    p.points = pts;
    p.u0 = [pts, wrap](Real x) { return exact::piecewise_linear_value(pts, wrap(x)); };
}

void read_exact(io::KeyReader &r, ScalarProblem &p, bool riemann) {
    const std::string ex = r.choice("exact.kind");
    const bool inflow = p.left == ScalarBoundary::inflow || p.right == ScalarBoundary::inflow;
    if ((ex == "auto" || ex == "riemann") && riemann) {
        p.riemann.emplace(p.flux, p.u0(p.xmin), p.u0(p.xmax), p.jumps.front());
    } else if (ex == "riemann") {
        r.fail("exact.kind", "\"riemann\" needs initial.kind = \"riemann\"");
    } else if ((ex == "auto" || ex == "lax_oleinik") && !riemann &&
               (p.jumps.empty() || !p.points.empty()) && !inflow) {
        const flux::Curvature c = p.flux.curvature(p.u_min, p.u_max);
        if (c != flux::Curvature::convex && c != flux::Curvature::concave) {
            if (ex == "lax_oleinik")
                r.fail("exact.kind", "\"lax_oleinik\" needs a flux convex or concave on the data");
        } else if (!p.points.empty()) {
            p.lax_oleinik = exact::ScalarHopf::piecewise_linear(p.flux, p.points, p.periodic());
        } else {
            p.lax_oleinik.emplace(p.flux, p.u0, p.u_min, p.u_max, p.periodic() ? p.length() : 0,
                                  p.xmin, p.xmax);
        }
    } else if (ex == "lax_oleinik") {
        r.fail("exact.kind",
               "\"lax_oleinik\" needs initial data without jumps or piecewise linear");
    }
}

} // namespace

exact::ScalarProblem read_scalar_problem(io::Config &cfg) {
    io::KeyReader r(cfg, scalar_problem_keys());
    ScalarProblem p;
    read_equation_and_domain(r, p);
    const bool periodic = p.periodic();
    const Real xmin = p.xmin, L = p.length();
    auto wrap = [periodic, xmin, L](Real x) {
        return periodic ? xmin + (x - xmin - L * std::floor((x - xmin) / L)) : x;
    };
    const std::string kind = r.choice("initial.kind");
    const bool riemann = kind == "riemann";
    if (kind == "piecewise_linear") {
        read_piecewise_data(r, p, wrap);
    } else if (riemann) {
        const Real ul = r.real("initial.left");
        const Real ur = r.real("initial.right");
        const Real x0 = r.real("initial.x0");
        p.u0 = [ul, ur, x0, wrap](Real x) { return wrap(x) < x0 ? ul : ur; };
        p.jumps = {x0};
        p.u_min = std::min(ul, ur);
        p.u_max = std::max(ul, ur);
    } else {
        read_expression_data(r, p, wrap);
    }
    if (!periodic) {
        p.left_value = r.real("domain.left_value", p.right_limit(p.xmin));
        p.right_value = r.real("domain.right_value", p.left_limit(p.xmax));
    }
    read_exact(r, p, riemann);
    return p;
}

} // namespace particula::problems
