#pragma once
// The conservative shallow-water run as the driver sees it (the same snapshot layout, totals and
// errors as ShallowWaterSimulation, with the particles at the centres of their segments).
#include <string>
#include <utility>
#include <vector>

#include "particula/core/simulation.hpp"
#include "particula/methods/shallow_water/conservative.hpp"
#include "particula/methods/shallow_water/simulation.hpp"

namespace particula::shallow_water {

class ConservativeSimulation : public Simulation {
public:
    ConservativeSimulation(ConservativeSolver solver, ExactSolution exact,
                           std::vector<std::pair<std::string, std::string>> scheme_info = {});

    int dimension() const override { return 1; }
    Real time() const override { return m_solver.time(); }
    std::size_t particle_count() const override { return m_solver.size(); }
    Real step(Real t_stop) override { return m_solver.step(t_stop); }
    Snapshot snapshot() const override;
    /// mass, momentum, energy (see ConservativeSolver::totals).
    std::vector<Total> totals() const override;
    /// "depth" and "u" at the segment centres, weighted by the segment lengths.
    std::vector<FieldError> errors() const override;

    const ConservativeSolver &solver() const { return m_solver; }

private:
    ConservativeSolver m_solver;
    ExactSolution m_exact;
    std::vector<std::pair<std::string, std::string>> m_scheme;
};

} // namespace particula::shallow_water
