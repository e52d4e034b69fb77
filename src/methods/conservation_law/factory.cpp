#include "particula/methods/conservation_law/factory.hpp"

#include <array>
#include <span>

#include <fmt/format.h>

#include "particula/exact/scalar_problem.hpp"
#include "particula/methods/conservation_law/simulation.hpp"

namespace particula::conservation_law {

std::unique_ptr<Simulation> make_conservation_law(io::Config &cfg) {
    exact::ScalarProblem problem = exact::read_scalar_problem(cfg);
    const auto count =
        std::size_t(cfg.integer("particles.count", std::nullopt, io::Bounds::at_least(4)));
    SolverSettings s;
    const std::string shocks = cfg.choice("conservation_law.shocks", {"merge", "track"}, "merge");
    s.shocks = shocks == "track" ? ShockTreatment::track : ShockTreatment::merge;
    // Remark 12 of the paper: h < d_max < 2h keeps the particle count about constant.
    const Real factor =
        cfg.real("conservation_law.d_max", Real(4) / 3, io::Bounds{1, 2, true, false});
    s.d_max = factor * problem.length() / Real(count);
    if (cfg.has("source.g")) {
        // Sect. 7 of the paper: no exact solution, conservation only up to the source.
        const expr::Expression g = cfg.expression("source.g", {"x", "u"});
        s.source = [g](Real x, Real u) {
            const std::array<Real, 2> v{x, u};
            return g(std::span<const Real>(v));
        };
        s.dt = cfg.real("time.dt", std::nullopt, io::Bounds::positive());
        s.d_min = cfg.real("conservation_law.d_min", 1e-3, io::Bounds{0, 1, false, true}) *
                  problem.length() / Real(count);
        problem.riemann.reset();
        problem.lax_oleinik.reset();
    }
    if (s.shocks == ShockTreatment::track) {
        const flux::Curvature c = problem.flux.curvature(problem.u_min, problem.u_max);
        if (c != flux::Curvature::convex && c != flux::Curvature::concave)
            cfg.fail("conservation_law.shocks",
                     fmt::format("\"track\" needs a flux convex or concave on the data range "
                                 "[{}, {}]; use \"merge\"",
                                 problem.u_min, problem.u_max));
    }
    try {
        return std::make_unique<ConservationLawSimulation>(std::move(problem), s, count);
    } catch (const InputError &e) {
        cfg.fail("initial", e.what());
    }
}

} // namespace particula::conservation_law
