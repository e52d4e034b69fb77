#pragma once
// The particle method of particle_solver.hpp behind the driver's Simulation interface: initial
// sampling, snapshots (Values, ShockFlags, the interpolant and exact curves), totals and errors.
#include <cstddef>
#include <vector>

#include "particula/core/simulation.hpp"
#include "particula/exact/scalar_problem.hpp"
#include "particula/methods/conservation_law/particle_solver.hpp"

namespace particula::conservation_law {

/// Equidistant particles x_k = xmin + k h, h = L/count (count + 1 of them on a bounded domain),
/// and two particles, the left and right limits, at every listed jump.
void initial_particles(const exact::ScalarProblem &problem, std::size_t count, std::vector<Real> &x,
                       std::vector<Real> &u);

/// L1, L2 and Linf of a piecewise solution against the exact solution at time t over
/// [xmin, xmax]: Gauss-Legendre (8 points) on every interval between nodes, split at the exact
/// shocks, so that the norms are those of the functions, not of samples.
FieldError solution_error(const flux::Flux &flux, const std::vector<Node> &nodes,
                          const exact::ScalarProblem &problem, Real t);

class ConservationLawSimulation : public Simulation {
public:
    ConservationLawSimulation(exact::ScalarProblem problem, SolverSettings settings,
                              std::size_t count);

    int dimension() const override { return 1; }
    Real time() const override { return m_solver.time(); }
    std::size_t particle_count() const override { return m_solver.size(); }
    Real step(Real t_stop) override;
    Snapshot snapshot() const override;
    std::vector<Total> totals() const override;
    std::vector<FieldError> errors() const override;
    bool save_state(io::StateWriter &w) const override {
        m_solver.save_state(w);
        return true;
    }
    void load_state(io::StateReader &r) override { m_solver.load_state(r); }

    const ParticleSolver &solver() const { return m_solver; }
    const exact::ScalarProblem &problem() const { return m_problem; }

private:
    exact::ScalarProblem m_problem;
    ParticleSolver m_solver;
};

} // namespace particula::conservation_law
