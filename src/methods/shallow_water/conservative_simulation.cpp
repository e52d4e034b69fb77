#include "particula/methods/shallow_water/conservative_simulation.hpp"

namespace particula::shallow_water {

Snapshot ConservativeSimulation::snapshot() const {
    const ConservativeSolver &s = m_solver;
    const ConservativeOptions &o = s.options();
    Snapshot snap = particle_snapshot(s.time(), o.lo, o.hi, o.boundary == Boundary::periodic,
                                      s.centres(), s.depths(), s.u(), s.volumes(), s.ids(),
                                      [&s](Real x) { return s.bed(x); });
    if (m_exact) snap.curves.push_back(exact_curve(m_exact, o.lo, o.hi, s.time()));
    snap.scheme = m_scheme;
    return snap;
}

std::vector<FieldError> ConservativeSimulation::errors() const {
    if (!m_exact) return {};
    const ConservativeSolver &s = m_solver;
    return particle_errors(m_exact, s.time(), s.centres(), s.depths(), s.u(), s.lengths());
}

} // namespace particula::shallow_water
