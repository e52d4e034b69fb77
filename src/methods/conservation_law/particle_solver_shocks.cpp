// The one place where the shock treatments differ.  merge: colliding particles become one
// (particle_solver_merge.cpp), located as a jump on output (particle_solver_reconstruction.cpp);
// shock_particles: they become a shock particle with two states
// (particle_solver_shock_particles.cpp), a jump of the chain itself;
// envelope: collisions are no events, the chain folds and the Lax-Oleinik envelope picks the
// solution (particle_solver_envelope.cpp).  Insertion, boundaries and the event queue are shared.
#include "particula/methods/conservation_law/particle_solver.hpp"

#include <algorithm>

#include "particula/core/error.hpp"

namespace particula::conservation_law {

void ParticleSolver::schedule_collision(std::size_t i, std::size_t j, Real gap0) {
    switch (m_settings.shocks) {
    case ShockTreatment::merge:
    case ShockTreatment::shock_particles: {
        const Real t = gap0 / (m_c[i] - m_c[j]);
        m_queue.push({std::max(t, m_t), EventKind::collision, i, j, m_version[i], m_version[j]});
        return;
    }
    case ShockTreatment::envelope:
        return; // the particles pass each other
    }
}

void ParticleSolver::collide(std::size_t i) {
    switch (m_settings.shocks) {
    case ShockTreatment::merge:
        if (tracked_collision(i))
            shock_collide(i);
        else
            merge(i);
        return;
    case ShockTreatment::shock_particles:
        shock_collide(i);
        return;
    case ShockTreatment::envelope:
        break; // never scheduled
    }
    PARTICULA_ASSERT(false);
}

bool ParticleSolver::tracked_collision(std::size_t i) const {
    if (!m_has_inflection) return false;
    const std::size_t j = m_next[i];
    const bool near_shock = is_shock(i) || is_shock(j) || (has_prev(i) && is_shock(m_prev[i])) ||
                            (has_next(j) && is_shock(m_next[j]));
    return near_shock || is_inflection(i) || is_inflection(j);
}

std::vector<Node> ParticleSolver::located_solution() const {
    switch (m_settings.shocks) {
    case ShockTreatment::merge:
        return merge_reconstruction();
    case ShockTreatment::shock_particles: {
        // The chain is single valued: each shock particle is a jump of its two states.
        std::vector<Node> nodes;
        std::vector<char> flags;
        chain(nodes, flags);
        return nodes;
    }
    case ShockTreatment::envelope:
        break;
    }
    return track_reconstruction();
}

std::vector<Real> ParticleSolver::shock_flags(const std::vector<std::size_t> &order) const {
    switch (m_settings.shocks) {
    case ShockTreatment::merge: {
        std::vector<Real> flags;
        flags.reserve(order.size());
        for (const std::size_t i : order) flags.push_back(Real(m_shock[i]));
        return flags;
    }
    case ShockTreatment::shock_particles: {
        std::vector<Real> flags;
        flags.reserve(order.size());
        for (const std::size_t i : order) flags.push_back(Real(m_kind[i]));
        return flags;
    }
    case ShockTreatment::envelope:
        break;
    }
    return hidden_flags(order);
}

} // namespace particula::conservation_law
