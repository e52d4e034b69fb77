#pragma once
// The shallow-water run as the driver sees it: the solver, its exact solution (if any) for
// errors and plots, and the snapshot layout (HDF5 Heights and Velocities, CSV x, vx, depth, m).
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "particula/core/simulation.hpp"
#include "particula/exact/shallow_water.hpp"
#include "particula/methods/shallow_water/solver.hpp"

namespace particula::shallow_water {

using ExactSolution = std::function<exact::ShallowWaterState(Real x, Real t)>;

/// The exact solution at time t on 2001 points of [lo, hi], as the curve `exact` (x, depth, vx).
Curve exact_curve(const ExactSolution &exact, Real lo, Real hi, Real t);
/// "depth" and "u" at the particles x against the exact solution at time t, each error
/// weighted by the particle's length d_j (see ShallowWaterSimulation::errors).
std::vector<FieldError> particle_errors(const ExactSolution &exact, Real t,
                                        const std::vector<Real> &x, const std::vector<Real> &h,
                                        const std::vector<Real> &u, const std::vector<Real> &d);
/// The particle columns of a 1D shallow-water snapshot (coordinates, velocities, depths, masses,
/// bed) on the domain [lo, hi].
Snapshot particle_snapshot(Real t, Real lo, Real hi, bool periodic, const std::vector<Real> &x,
                           const std::vector<Real> &h, const std::vector<Real> &u,
                           const std::vector<Real> &m, const std::vector<ParticleId> &ids,
                           const std::function<Real(Real)> &bed);

using SchemeInfo = std::vector<std::pair<std::string, std::string>>;

/// What both schemes' runs share: the solver S (Solver or ConservativeSolver), the exact
/// solution, the scheme's description for the snapshots, and the driver's calls that only
/// forward to the solver.
template <class S>
class SchemeSimulation : public Simulation {
public:
    SchemeSimulation(S solver, ExactSolution exact, SchemeInfo scheme_info)
        : m_solver(std::move(solver)), m_exact(std::move(exact)), m_scheme(std::move(scheme_info)) {
    }

    int dimension() const override { return 1; }
    Real time() const override { return m_solver.time(); }
    std::size_t particle_count() const override { return m_solver.size(); }
    Real step(Real t_stop) override { return m_solver.step(t_stop); }
    /// mass, momentum, energy (see Totals).
    std::vector<Total> totals() const override {
        const Totals t = m_solver.totals();
        return {{"mass", t.mass}, {"momentum", t.momentum}, {"energy", t.energy}};
    }

    bool save_state(io::StateWriter &w) const override {
        m_solver.save_state(w);
        return true;
    }
    void load_state(io::StateReader &r) override { m_solver.load_state(r); }

    const S &solver() const { return m_solver; }
    bool has_exact() const { return bool(m_exact); }

protected:
    S m_solver;
    ExactSolution m_exact;
    SchemeInfo m_scheme;
};

class ShallowWaterSimulation : public SchemeSimulation<Solver> {
public:
    ShallowWaterSimulation(Solver solver, ExactSolution exact, SchemeInfo scheme_info = {})
        : SchemeSimulation(std::move(solver), std::move(exact), std::move(scheme_info)) {}

    Snapshot snapshot() const override;
    /// "depth" and "u" against the exact solution at the particles:
    /// L1 = sum_j |e_j| D_j, L2 = (sum_j e_j^2 D_j)^1/2, Linf = max_j |e_j|, with D_j the
    /// particle's Voronoi length (Solver::voronoi_lengths).  Empty without an exact solution.
    std::vector<FieldError> errors() const override;
};

} // namespace particula::shallow_water
