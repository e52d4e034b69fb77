#include "particula/methods/characteristics/keys.hpp"

#include "particula/methods/characteristics/simulation.hpp"

namespace particula::characteristics {

const io::EnumNames<integrators::Scheme> &integrator_names() {
    static const io::EnumNames<integrators::Scheme> names{
        {integrators::Scheme::rk4, "rk4"}, {integrators::Scheme::rk2_midpoint, "rk2"}};
    return names;
}

const io::KeyTable &keys() {
    using io::Bounds;
    using io::Key;
    const Settings d;
    static const io::KeyTable table(
        "characteristics",
        {
            Key::real("domain.xmin", std::nullopt).doc("left end").example_value(Real(0)),
            Key::real("domain.xmax", std::nullopt)
                .doc("right end, > domain.xmin; constant expressions such as \"2*pi\" allowed")
                .example_value(std::string("2*pi")),
            Key::boolean("domain.periodic", d.domain.periodic).doc("periodic wrap of [xmin, xmax)"),
            Key::integer("particles.count", std::nullopt, Bounds::at_least(2))
                .doc("particles, at the cell centres")
                .example_value(std::int64_t(100)),
            Key::expression("velocity.v", {"x"}, std::nullopt)
                .doc("v(x)")
                .example_value(std::string("1 + 0.5*sin(x)")),
            Key::expression("velocity.dv", {"x"}, std::nullopt)
                .optional_key("the automatic derivative of velocity.v")
                .example_value(std::string("0.5*cos(x)"))
                .doc("v'(x), checked against the automatic derivative of velocity.v"),
            Key::expression("initial.rho", {"x"}, "1").doc("rho0(x)"),
            Key::choice("time.integrator", integrator_names(), d.scheme)
                .doc("rk4, or rk2 (explicit midpoint)"),
            Key::real("time.dt", d.dt, Bounds::positive())
                .doc("fixed step; not with time.steps (particula convergence halves time.dt)")
                .used_unless_given("time.steps"),
            Key::integer("time.steps", std::nullopt, Bounds::at_least(1))
                .optional_key("the step is time.dt")
                .example_value(std::int64_t(10))
                .doc("number of steps to time.end; not with time.dt"),
        });
    return table;
}

} // namespace particula::characteristics
