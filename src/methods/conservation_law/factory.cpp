#include "particula/methods/conservation_law/factory.hpp"

#include <array>
#include <span>

#include "particula/methods/conservation_law/keys.hpp"
#include "particula/methods/conservation_law/simulation.hpp"
#include "particula/problems/scalar_problem.hpp"

namespace particula::conservation_law {

std::unique_ptr<Simulation> make_conservation_law(io::Config &cfg) {
    exact::ScalarProblem problem = problems::read_scalar_problem(cfg);
    io::KeyReader r(cfg, keys());
    const auto count = std::size_t(r.integer("particles.count"));
    SolverSettings s;
    s.shocks = r.choice("conservation_law.shocks", shock_names());
    s.d_max = r.real("conservation_law.d_max") * problem.length() / Real(count);
    if (r.has("source.g")) {
        // Sect. 7 of the paper: no exact solution, conservation only up to the source.
        const expr::Expression g = r.expression("source.g");
        s.source = [g](Real x, Real u) {
            const std::array<Real, 2> v{x, u};
            return g(std::span<const Real>(v));
        };
        s.dt = r.real("time.dt");
        s.d_min = r.real("conservation_law.d_min") * problem.length() / Real(count);
        problem.riemann.reset();
        problem.lax_oleinik.reset();
    }
    try {
        return std::make_unique<ConservationLawSimulation>(std::move(problem), s, count);
    } catch (const InputError &e) {
        cfg.fail("initial", e.what());
    }
}

} // namespace particula::conservation_law
