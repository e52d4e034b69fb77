#pragma once
// The 2D shallow-water run as the driver sees it: the conservative particles, the exact or
// reference solution (if any) for errors and plots, and the snapshot layout (HDF5 Heights,
// Velocities, Masses, Bathymetry, SmoothingLengths).
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "particula/core/simulation.hpp"
#include "particula/exact/shallow_water_2d.hpp"
#include "particula/methods/shallow_water/conservative_2d.hpp"
#include "particula/methods/shallow_water/simulation.hpp"

namespace particula::shallow_water {

struct ExactSolution2D {
    /// Depth and velocity at (x, y, t); empty where none is known.
    std::function<exact::ShallowWaterState2D(Real x, Real y, Real t)> sample;
    /// A profile of the solution at time t for the plots (x or r, depth, vx or v); may be empty.
    std::function<Curve(Real t)> curve;
};

class ConservativeSimulation2D : public Simulation {
public:
    ConservativeSimulation2D(ConservativeSolver2D solver, ExactSolution2D exact,
                             SchemeInfo scheme_info = {})
        : m_solver(std::move(solver)), m_exact(std::move(exact)), m_scheme(std::move(scheme_info)) {
    }

    int dimension() const override { return 2; }
    Real time() const override { return m_solver.time(); }
    std::size_t particle_count() const override { return m_solver.size(); }
    Real step(Real t_stop) override { return m_solver.step(t_stop); }
    Snapshot snapshot() const override;
    /// mass, momentum_x, momentum_y, energy.
    std::vector<Total> totals() const override;
    /// "depth", "u", "v" at the particles against the exact solution, each error weighted by the
    /// particle's area: L1 = sum_i |e_i| a_i (an integral over the plane).
    std::vector<FieldError> errors() const override;
    bool save_state(io::StateWriter &w) const override {
        m_solver.save_state(w);
        return true;
    }
    void load_state(io::StateReader &r) override { m_solver.load_state(r); }

    const ConservativeSolver2D &solver() const { return m_solver; }

private:
    ConservativeSolver2D m_solver;
    ExactSolution2D m_exact;
    SchemeInfo m_scheme;
};

} // namespace particula::shallow_water
