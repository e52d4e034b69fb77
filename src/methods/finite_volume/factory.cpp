#include "particula/methods/finite_volume/factory.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "particula/methods/finite_volume/keys.hpp"
#include "particula/methods/finite_volume/solver.hpp"
#include "particula/problems/scalar_problem.hpp"

namespace particula::finite_volume {

namespace {

class FvSimulation : public Simulation {
public:
    explicit FvSimulation(FvSolver solver) : m_solver(std::move(solver)) {}
    int dimension() const override { return 1; }
    Real time() const override { return m_solver.time(); }
    std::size_t particle_count() const override { return m_solver.cells(); }
    Real step(Real t_stop) override { return m_solver.step(t_stop); }

    Snapshot snapshot() const override {
        const exact::ScalarProblem &p = m_solver.problem();
        Snapshot s;
        s.time = m_solver.time();
        s.box_lo = {p.xmin, 0, 0};
        s.box_size = {p.length(), 0, 0};
        s.periodic = {p.periodic(), false, false};
        for (std::size_t i = 0; i < m_solver.cells(); ++i) {
            s.coordinates.push_back({m_solver.center(i), 0, 0});
            s.ids.push_back(ParticleId(i + 1));
        }
        s.add(fields::conserved_values, m_solver.values());
        s.scheme = {{"Method", "finite volume: Godunov flux, MUSCL, SSP-RK2"},
                    {"Flux", p.flux.name()}};
        if (p.has_exact()) {
            const Real t = m_solver.time();
            std::vector<Real> xs;
            for (int k = 0; k <= 2000; ++k) xs.push_back(p.xmin + p.length() * k / 2000);
            for (Real sx : p.exact_shocks(t)) {
                xs.push_back(sx - 1e-9 * p.length());
                xs.push_back(sx + 1e-9 * p.length());
            }
            std::sort(xs.begin(), xs.end());
            Curve ex{"exact", Table({"x", "u"})};
            for (Real x : xs) ex.table.add_row({x, p.exact(x, t)});
            s.curves.push_back(std::move(ex));
        }
        return s;
    }

    std::vector<Total> totals() const override {
        if (m_solver.problem().periodic()) return {{"mass", m_solver.mass()}};
        return {{"mass", m_solver.mass()}, {"mass_balance", m_solver.mass_balance()}};
    }

    std::vector<FieldError> errors() const override {
        if (!m_solver.problem().has_exact()) return {};
        return {m_solver.error()};
    }

    bool save_state(io::StateWriter &w) const override {
        m_solver.save_state(w);
        return true;
    }
    void load_state(io::StateReader &r) override { m_solver.load_state(r); }

private:
    FvSolver m_solver;
};

} // namespace

std::unique_ptr<Simulation> make_finite_volume(io::Config &cfg) {
    exact::ScalarProblem problem = problems::read_scalar_problem(cfg);
    io::KeyReader r(cfg, keys());
    const auto cells = std::size_t(r.integer("particles.count"));
    const Limiter limiter = r.choice("finite_volume.limiter", limiter_names());
    const Real cfl = r.real("time.cfl");
    return std::make_unique<FvSimulation>(FvSolver(std::move(problem), cells, limiter, cfl));
}

} // namespace particula::finite_volume
