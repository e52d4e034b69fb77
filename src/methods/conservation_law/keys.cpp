#include "particula/methods/conservation_law/keys.hpp"

#include "particula/problems/scalar_problem.hpp"

namespace particula::conservation_law {

const io::EnumNames<ShockTreatment> &shock_names() {
    // "track" is the envelope treatment's former name, still accepted.
    static const io::EnumNames<ShockTreatment> names{
        {ShockTreatment::merge, "merge"},
        {ShockTreatment::envelope, "envelope"},
        {ShockTreatment::envelope, "track"},
        {ShockTreatment::shock_particles, "shock_particles"}};
    return names;
}

const io::KeyTable &keys() {
    using io::Bounds;
    using io::Key;
    const SolverSettings d;
    static const io::KeyTable table(
        "conservation_law",
        {
            Key::integer("particles.count", std::nullopt, Bounds::at_least(4))
                .doc("particles; the initial spacing is h = (xmax - xmin)/count")
                .example_value(std::int64_t(200)),
            Key::choice("conservation_law.shocks", shock_names(), d.shocks)
                .doc("shocks: merge colliding particles; envelope (alias track): let them pass "
                     "and take the Lax-Oleinik envelope of the folded chain (flux convex or "
                     "concave on the data, or monotone data across one inflection point); "
                     "shock_particles: they become a shock particle with two states at the "
                     "Rankine-Hugoniot speed that absorbs the particles reaching it"),
            // Remark 12 of the paper: h < d_max < 2h keeps the particle count about constant.
            Key::real("conservation_law.d_max", Real(4) / 3, Bounds{1, 2, true, false})
                .doc("insertion distance in units of h"),
            Key::expression("source.g", {"x", "u"}, std::nullopt)
                .optional_key("no source: exact events, no time step")
                .example_value(std::string("-u"))
                .doc("source g(x, u) of u_t + f(u)_x = g (Sect. 7 of the paper)"),
            Key::real("time.dt", std::nullopt, Bounds::positive())
                .doc("RK4 step of the characteristics with a source")
                .used_when_given("source.g")
                .example_value(Real(0.01)),
            Key::real("conservation_law.d_min", 1e-3, Bounds{0, 1, false, true})
                .doc("merge distance in units of h with a source")
                .used_when_given("source.g"),
        },
        {&problems::scalar_problem_keys()});
    return table;
}

} // namespace particula::conservation_law
