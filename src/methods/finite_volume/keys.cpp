#include "particula/methods/finite_volume/keys.hpp"

#include "particula/problems/scalar_problem.hpp"

namespace particula::finite_volume {

const io::EnumNames<Limiter> &limiter_names() {
    static const io::EnumNames<Limiter> names{
        {Limiter::minmod, "minmod"}, {Limiter::mc, "mc"}, {Limiter::none, "none"}};
    return names;
}

const io::KeyTable &keys() {
    using io::Bounds;
    using io::Key;
    // A forward-Euler stage of MUSCL is TVD only for cfl <= 1/2 in the worst case.  With the MC
    // limiter (slopes up to twice the differences) cfl = 0.9 clips smooth slopes and the scheme
    // drops to first order, so its default is 0.45; minmod keeps order 2 at 0.9 (measured).
    auto cfl = [](const io::KeyValues &v) -> std::optional<io::KeyValue> {
        return v.string("finite_volume.limiter") == limiter_names().name(Limiter::mc) ? 0.45 : 0.9;
    };
    static const io::KeyTable table(
        "finite_volume",
        {
            Key::integer("particles.count", std::nullopt, Bounds::at_least(4))
                .doc("cells")
                .example_value(std::int64_t(200)),
            Key::choice("finite_volume.limiter", limiter_names(), Limiter::minmod)
                .doc("MUSCL slope limiter (none: first-order Godunov)"),
            Key::real("time.cfl", std::nullopt, Bounds{0, 1, true, false})
                .default_by(cfl, "0.9, 0.45 with the mc limiter")
                .doc("CFL number: dt = cfl dx / max |f'(u)|"),
        },
        {&problems::scalar_problem_keys()});
    return table;
}

} // namespace particula::finite_volume
