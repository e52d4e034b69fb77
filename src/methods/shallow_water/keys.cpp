#include "particula/methods/shallow_water/keys.hpp"

namespace particula::shallow_water {

const io::EnumNames<Boundary> &boundary_names() {
    static const io::EnumNames<Boundary> names{
        {Boundary::periodic, "periodic"}, {Boundary::wall, "wall"}, {Boundary::open, "open"}};
    return names;
}

const io::EnumNames<NeighbourMode> &neighbour_names() {
    static const io::EnumNames<NeighbourMode> names{{NeighbourMode::nearest, "nearest"},
                                                    {NeighbourMode::radius, "radius"}};
    return names;
}

const io::EnumNames<integrators::Scheme> &integrator_names() {
    static const io::EnumNames<integrators::Scheme> names{{integrators::Scheme::rk4, "rk4"},
                                                          {integrators::Scheme::rk2_heun, "rk2"}};
    return names;
}

const io::EnumNames<Scheme> &scheme_names() {
    static const io::EnumNames<Scheme> names{{Scheme::mls, "mls"},
                                             {Scheme::conservative, "conservative"}};
    return names;
}

const io::EnumNames<Limiter> &limiter_names() {
    static const io::EnumNames<Limiter> names{{Limiter::none, "none"},
                                              {Limiter::minmod, "minmod"},
                                              {Limiter::mc, "mc"},
                                              {Limiter::van_leer, "van_leer"}};
    return names;
}

const io::EnumNames<bool> &viscosity_names() {
    static const io::EnumNames<bool> names{{false, "none"}, {true, "von_neumann_richtmyer"}};
    return names;
}

namespace {

using io::Bounds;
using io::Key;
using io::KeyValue;
using io::KeyValues;

bool is_kind(const KeyValues &v, const char *kind) { return v.string("initial.kind") == kind; }

/// Keys of the lecture's MLS scheme only.
Key mls_only(Key k) {
    k.when.insert(k.when.begin(), io::Clause{"shallow_water.scheme", {"mls"}});
    return k;
}

/// A default that is `special` for initial.kind = `kind` and `otherwise` else.
template <class T>
auto by_kind(const char *kind, T special, T otherwise) {
    return [=](const KeyValues &v) -> std::optional<KeyValue> {
        return is_kind(v, kind) ? special : otherwise;
    };
}

std::vector<Key> initial_keys() {
    return {
        Key::expression("bathymetry", {"x"}, "0")
            .doc("bed b(x); with initial.kind = expression optional (a flat bed without it)")
            .used_when("domain.dimension", {"1"})
            .used_when("initial.kind", {"expression", "lake_at_rest"}),
        Key::expression("initial.depth", {"x"}, std::nullopt)
            .doc("depth h0(x) (simple_wave: periodic); particles where it is positive")
            .used_when("domain.dimension", {"1"})
            .used_when("initial.kind", {"expression", "simple_wave"})
            .example_value(std::string("1 + 0.2*exp(-100*(x - 0.5)^2)")),
        Key::expression("initial.velocity", {"x"}, "0")
            .doc("velocity u0(x)")
            .used_when("domain.dimension", {"1"})
            .used_when("initial.kind", {"expression"}),
        Key::real("initial.surface", 1.0)
            .doc("surface level of the lake: h = surface - b, u = 0")
            .used_when("initial.kind", {"lake_at_rest"}),
        Key::real("initial.left.depth", std::nullopt, Bounds::non_negative())
            .doc("depth left of the dam")
            .used_when("initial.kind", {"dam_break"})
            .example_value(Real(1)),
        Key::real("initial.left.velocity", 0.0)
            .doc("velocity left of the dam")
            .used_when("initial.kind", {"dam_break"}),
        Key::real("initial.right.depth", std::nullopt, Bounds::non_negative())
            .doc("depth right of the dam (0: dry)")
            .used_when("initial.kind", {"dam_break"})
            .example_value(Real(0.5)),
        Key::real("initial.right.velocity", 0.0)
            .doc("velocity right of the dam")
            .used_when("initial.kind", {"dam_break"}),
        Key::real("initial.x0", std::nullopt)
            .default_by(
                [](const KeyValues &v) -> std::optional<KeyValue> {
                    return 0.5 * (v.real("domain.lo") + v.real("domain.hi"));
                },
                "mid-domain")
            .bounds_by(
                [](const KeyValues &v) {
                    return Bounds{v.real("domain.lo"), v.real("domain.hi"), true, true};
                },
                "inside (domain.lo, domain.hi)")
            .doc("position of the dam")
            .used_when("initial.kind", {"dam_break"}),
        // The particle depth is a label carried along (h' = -h u_x): a jump between two
        // particles never heals, so a wet-wet step is spread over a few spacings.
        Key::real("initial.smoothing", std::nullopt, Bounds::non_negative())
            .default_by(
                [](const KeyValues &v) -> std::optional<KeyValue> {
                    return v.real("initial.left.depth") > 0 && v.real("initial.right.depth") > 0
                               ? 1.0
                               : 0.0;
                },
                "1 with both sides wet, else 0")
            .doc("width of the tanh step, in initial spacings (0: sharp)")
            .used_when("shallow_water.scheme", {"mls"})
            .used_when("initial.kind", {"dam_break"}),
        Key::real("initial.reference_depth", 1.0, Bounds::positive())
            .doc("depth H where the wave's velocity is 0: u = 2 (sqrt(g h0) - sqrt(g H))")
            .used_when("initial.kind", {"simple_wave"}),
        Key::real("thacker.a", 1.0, Bounds::positive())
            .doc("bowl half width: bed h0 x^2/a^2")
            .used_when("initial.kind", {"thacker"}),
        Key::real("thacker.h0", 0.5, Bounds::positive())
            .doc("depth at the centre of the bowl")
            .used_when("initial.kind", {"thacker"}),
        Key::real("thacker.amplitude", 0.5)
            .doc("amplitude B of the oscillation")
            .used_when("initial.kind", {"thacker"}),
    };
}

std::vector<Key> mls_keys() {
    const Options d;
    const auto basis = [](const KeyValues &v) {
        return mls::basis_size(1, int(v.integer("mls.order")));
    };
    std::vector<Key> keys{
        Key::integer("mls.order", d.fit.order, Bounds::between(1, 3))
            .doc("order of the MLS polynomial"),
        Key::choice("mls.weight", mls::weight_kind_names(), mls::to_string(d.fit.weight.kind))
            .doc("MLS weight function"),
        Key::real("mls.alpha", mls::Weight::inverse_power().alpha, Bounds::between(0, 10))
            .doc("exponent of the inverse power")
            .used_when("mls.weight", {"inverse_power"}),
        Key::real("mls.alpha", mls::Weight::exponential().alpha, Bounds::between(0, 50))
            .doc("decay rate of the exponential")
            .used_when("mls.weight", {"exponential"}),
        Key::real("mls.alpha", mls::Weight::gaussian().alpha, Bounds::between(0, 100))
            .doc("1/sigma^2 of the Gaussian")
            .used_when("mls.weight", {"gaussian"}),
        Key::real("mls.epsilon", mls::Weight::inverse_power().epsilon, Bounds::between(1e-6, 10))
            .doc("regularisation of the inverse power at the centre")
            .used_when("mls.weight", {"inverse_power"}),
        Key::real("mls.max_condition", d.fit.max_condition, Bounds::between(10, 1e14))
            .doc("largest condition number of a fit"),
        Key::integer("mls.count", std::nullopt)
            .default_by([basis](const KeyValues &v)
                            -> std::optional<KeyValue> { return std::int64_t(2 * basis(v) + 1); },
                        "twice the basis size plus one")
            .bounds_by([basis](const KeyValues &v) { return Bounds::between(basis(v) + 1, 64); },
                       "in [basis size + 1, 64]")
            .doc("neighbours of a fit, the particle itself included"),
        Key::real("mls.radius_factor", d.radius_factor, Bounds::between(1.01, 10))
            .doc("support radius over the distance of the farthest neighbour"),
        Key::choice("mls.neighbours", neighbour_names(), d.neighbours)
            .doc("the mls.count nearest, or all within mls.radius"),
        Key::real("mls.radius", 3.5, Bounds::between(0.5, 100))
            .doc("search radius, in initial spacings")
            .used_when("mls.neighbours", {"radius"}),
    };
    for (auto &k : keys) k = mls_only(std::move(k));
    return keys;
}

std::vector<Key> stepping_keys() {
    const Options d;
    const ConservativeOptions dc;
    const char *vnr = "von_neumann_richtmyer";
    std::vector<Key> common{
        Key::real("time.cfl", d.cfl, Bounds{0, 2, true, false})
            .doc("dt = cfl min spacing / (c + |u| + viscous speed)")
            .used_when("shallow_water.scheme", {"mls"}),
        Key::real("time.cfl", dc.cfl, Bounds{0, 1, true, false})
            .doc("dt = cfl min segment / (c + compression speed)")
            .used_when("domain.dimension", {"1"})
            .used_when("shallow_water.scheme", {"conservative"}),
        Key::real("time.cfl", Options2D{}.cfl, Bounds{0, 1, true, false})
            .doc("2D: dt = cfl min smoothing length / signal speed")
            .used_when("domain.dimension", {"2"})
            .used_when("shallow_water.scheme", {"conservative"}),
        Key::real("time.dt", std::nullopt, Bounds::positive())
            .optional_key("the CFL step")
            .example_value(Real(1e-3))
            .doc("a fixed step instead of the CFL step"),
        Key::choice("conservative.limiter", limiter_names(), dc.limiter)
            .doc("slope limiter of the surface and velocity reconstruction (none: first order)")
            .used_when("domain.dimension", {"1"})
            .used_when("shallow_water.scheme", {"conservative"}),
        Key::real("conservative.split_front", dc.split_front, Bounds::non_negative())
            .doc("split the particle at a wet/dry front when it is longer than this many times "
                 "its neighbour (0: off; else > 1)")
            .used_when("domain.dimension", {"1"})
            .used_when("shallow_water.scheme", {"conservative"}),
    };
    std::vector<Key> keys{
        Key::choice("time.integrator", integrator_names(), d.scheme).doc("rk4, or rk2 (Heun)"),
        Key::choice("viscosity.model", viscosity_names(), std::nullopt)
            .default_by(by_kind<std::string>("dam_break", vnr, "none"),
                        "von_neumann_richtmyer for dam_break, else none")
            .doc("artificial viscosity (pair pressure Q = h (C_q du^2 + C_l c |du|))"),
        Key::real("viscosity.linear", 1.0, Bounds::between(0, 10))
            .doc("C_l")
            .used_unless("viscosity.model", {"none"}),
        Key::real("viscosity.quadratic", d.viscosity_quadratic, Bounds::between(0, 10))
            .doc("C_q")
            .used_unless("viscosity.model", {"none"}),
        Key::real("viscosity.riemann", std::nullopt, Bounds::between(0, 10))
            .default_by(by_kind("dam_break", 1.0, 0.0), "1 for dam_break, else 0")
            .doc("acoustic Riemann dissipation between neighbours on the jumps left by "
                 "MLS-slope reconstructions, times this (0: off; 1: full)"),
        Key::boolean("viscosity.riemann_tvd", false)
            .doc("bound the velocity reconstruction of the Riemann dissipation also by twice "
                 "the difference to the outer neighbour (MC, TVD)"),
        Key::real("particles.insert_gap", std::nullopt, Bounds::non_negative())
            .default_by(by_kind("dam_break", 2.5, 0.0), "2.5 for dam_break, else 0")
            .doc("insert a particle into every gap wider than this, in initial spacings "
                 "(0: off; else at least twice particles.merge_gap)"),
        Key::real("particles.merge_gap", std::nullopt, Bounds::non_negative())
            .default_by(by_kind("dam_break", 0.1, 0.0), "0.1 for dam_break, else 0")
            .doc("merge the two particles of every gap narrower than this, in initial "
                 "spacings (0: off)"),
    };
    for (auto &k : keys) common.push_back(mls_only(std::move(k)));
    return common;
}

} // namespace

const io::KeyTable &keys() {
    static const io::KeyTable table("shallow_water", [] {
        const Options d;
        std::vector<Key> all{
            Key::real("physics.gravity", d.gravity, Bounds::positive()).doc("g"),
            Key::choice("shallow_water.scheme", scheme_names(), Scheme::conservative)
                .doc("mls (the lecture's MLS derivatives) or conservative (volumes and pair "
                     "forces)"),
            Key::integer("domain.dimension", 1, Bounds::between(1, 2))
                .doc("1 (a line) or 2 (a plane: the conservative scheme only)"),
            Key::choice("initial.kind",
                        {"expression", "lake_at_rest", "dam_break", "simple_wave", "thacker"},
                        "expression")
                .doc("initial data"),
            Key::real("domain.lo", std::nullopt)
                .default_by(by_kind("thacker", -2.0, d.lo), "-2 for thacker, else 0")
                .doc("left end"),
            Key::real("domain.hi", std::nullopt)
                .default_by(by_kind("thacker", 2.0, d.hi), "2 for thacker, else 1")
                .doc("right end, > domain.lo (2D: the x range)"),
            Key::choice("domain.boundary", boundary_names(), std::nullopt)
                .default_by(
                    [](const KeyValues &v) -> std::optional<KeyValue> {
                        const std::string kind = v.string("initial.kind");
                        const bool plane = v.integer("domain.dimension") == 2;
                        return std::string(kind == "simple_wave"         ? "periodic"
                                           : kind == "thacker" && !plane ? "open"
                                                                         : "wall");
                    },
                    "periodic for simple_wave, open for thacker in 1D, else wall")
                .doc("periodic, reflecting walls, or open (particles that leave are removed)"),
            Key::integer("particles.count", 200, Bounds::between(8, 1e8))
                .doc("particles over the wet region"),
        };
        for (auto *part : {initial_keys, mls_keys, stepping_keys, keys_2d})
            for (auto &k : part()) all.push_back(std::move(k));
        return all;
    }());
    return table;
}

} // namespace particula::shallow_water
