// The keys of 2D shallow-water runs (domain.dimension = 2, the conservative particles).
#include <optional>
#include <string>
#include <vector>

#include "particula/methods/shallow_water/keys.hpp"

namespace particula::shallow_water {

const io::EnumNames<Dissipation2D> &dissipation_2d_names() {
    static const io::EnumNames<Dissipation2D> names{
        {Dissipation2D::riemann, "riemann"},
        {Dissipation2D::artificial_viscosity, "artificial_viscosity"}};
    return names;
}

const std::vector<std::string> &dam_names() {
    static const std::vector<std::string> names{"line", "circle"};
    return names;
}

namespace {

using io::Bounds;
using io::Key;
using io::KeyValue;
using io::KeyValues;

Key plane(Key k) {
    k.when.insert(k.when.begin(), io::Clause{"domain.dimension", {"2"}});
    return k;
}

/// -2 for thacker (its bowl is centred on the origin), else `otherwise`.
auto thacker_or(Real otherwise) {
    return [=](const KeyValues &v) -> std::optional<KeyValue> {
        return v.string("initial.kind") == "thacker" ? -2.0 : otherwise;
    };
}

} // namespace

std::vector<Key> keys_2d() {
    const Options2D d;
    std::vector<Key> keys{
        Key::real("domain.ylo", std::nullopt)
            .default_by(thacker_or(0.0), "-2 for thacker, else 0")
            .doc("lower end in y"),
        Key::real("domain.yhi", std::nullopt)
            .default_by(
                [](const KeyValues &v) -> std::optional<KeyValue> {
                    return v.string("initial.kind") == "thacker" ? 2.0 : 1.0;
                },
                "2 for thacker, else 1")
            .doc("upper end in y, > domain.ylo"),
        Key::choice("domain.boundary_y", boundary_names(), std::nullopt)
            .default_by([](const KeyValues &v)
                            -> std::optional<KeyValue> { return v.string("domain.boundary"); },
                        "domain.boundary")
            .doc("the sides y = ylo, yhi: wall, periodic or open (domain.boundary: the sides in "
                 "x)"),
        Key::expression("bathymetry", {"x", "y"}, "0")
            .doc("bed b(x, y)")
            .used_when("initial.kind", {"expression", "lake_at_rest"}),
        Key::expression("initial.depth", {"x", "y"}, std::nullopt)
            .doc("depth h0(x, y); particles where it is positive")
            .used_when("initial.kind", {"expression"})
            .example_value(std::string("1 + 0.1*exp(-10*((x - 0.5)^2 + (y - 0.5)^2))")),
        Key::expression("initial.velocity", {"x", "y"}, "0")
            .doc("x velocity u0(x, y)")
            .used_when("initial.kind", {"expression"}),
        Key::expression("initial.velocity_y", {"x", "y"}, "0")
            .doc("y velocity v0(x, y)")
            .used_when("initial.kind", {"expression"}),
        Key::choice("initial.dam", dam_names(), "line")
            .doc("the dam: the line x = initial.x0, or a circle of initial.radius around "
                 "(initial.x0, initial.y0); the left depth is behind it (x < x0, inside)")
            .used_when("initial.kind", {"dam_break"}),
        Key::real("initial.y0", std::nullopt)
            .default_by(
                [](const KeyValues &v) -> std::optional<KeyValue> {
                    return 0.5 * (v.real("domain.ylo") + v.real("domain.yhi"));
                },
                "mid-domain")
            .doc("y of the centre of a circular dam")
            .used_when("initial.kind", {"dam_break"})
            .used_when("initial.dam", {"circle"}),
        Key::real("initial.radius", std::nullopt, Bounds::positive())
            .doc("radius of a circular dam")
            .used_when("initial.kind", {"dam_break"})
            .used_when("initial.dam", {"circle"})
            .example_value(Real(0.25)),
        Key::real("conservative.eta", d.eta, Bounds::between(1, 3))
            .doc("smoothing length over the square root of the particle's area")
            .used_when("shallow_water.scheme", {"conservative"}),
        Key::boolean("conservative.gradient_correction", d.correct_gradients)
            .doc("kernel gradients corrected to be exact for linear fields (Bonet & Lok 1999)")
            .used_when("shallow_water.scheme", {"conservative"}),
        Key::choice("conservative.dissipation", dissipation_2d_names(), d.dissipation)
            .doc("between approaching particles: riemann (the acoustic Riemann solver on "
                 "limited reconstructions to the pair's midpoint) or artificial_viscosity "
                 "(Monaghan 1992)")
            .used_when("shallow_water.scheme", {"conservative"}),
        Key::real("conservative.alpha", d.alpha, Bounds::between(0, 10))
            .doc("linear artificial viscosity (Monaghan 1992)")
            .used_when("shallow_water.scheme", {"conservative"})
            .used_when("conservative.dissipation", {"artificial_viscosity"}),
        Key::real("conservative.beta", d.beta, Bounds::between(0, 10))
            .doc("quadratic artificial viscosity")
            .used_when("shallow_water.scheme", {"conservative"})
            .used_when("conservative.dissipation", {"artificial_viscosity"}),
    };
    for (auto &k : keys) k = plane(std::move(k));
    return keys;
}

} // namespace particula::shallow_water
