// Event-driven time stepping: every neighbour pair has one event (a collision or the moment its
// gap reaches d_max), kept in a priority queue with version stamps, so that a stale event is
// recognised when it comes up and only the pairs around an event are rescheduled.
#include "particula/methods/conservation_law/particle_solver.hpp"

#include <algorithm>

namespace particula::conservation_law {

void ParticleSolver::schedule_pair(std::size_t i) {
    if (m_settings.source || !has_next(i)) return;
    const std::size_t j = m_next[i];
    if (j == i) return;
    if (is_shock(i) || is_shock(j)) return schedule_shock_pair(i);
    const Real gap0 = m_X[j] + (wraps(i) ? period() : 0) - m_X[i];
    const Real ci = m_c[i], cj = m_c[j];
    if (ci > cj) {
        schedule_collision(i, j, gap0);
    } else if (cj > ci) {
        const Real t = (m_settings.d_max - gap0) / (cj - ci);
        m_queue.push({std::max(t, m_t), EventKind::insert, i, j, m_version[i], m_version[j]});
    }
}

void ParticleSolver::schedule_inflow() {
    if (m_settings.source) return;
    if (m_settings.left == Boundary::inflow && m_head != none && m_c[m_head] > 0) {
        const Real t = (m_settings.lo + m_settings.d_max - m_X[m_head]) / m_c[m_head];
        m_queue.push({std::max(t, m_t), EventKind::inflow_left, m_head, m_head, m_version[m_head],
                      m_version[m_head]});
    }
    if (m_settings.right == Boundary::inflow && m_tail != none && m_c[m_tail] < 0) {
        const Real t = (m_settings.hi - m_settings.d_max - m_X[m_tail]) / m_c[m_tail];
        m_queue.push({std::max(t, m_t), EventKind::inflow_right, m_tail, m_tail, m_version[m_tail],
                      m_version[m_tail]});
    }
}

bool ParticleSolver::valid(const Event &e) const {
    if (!m_alive[e.i] || m_version[e.i] != e.vi) return false;
    switch (e.kind) {
    case EventKind::insert:
    case EventKind::collision:
        return m_alive[e.j] && m_version[e.j] == e.vj && m_next[e.i] == e.j;
    case EventKind::inflow_left:
        return e.i == m_head;
    case EventKind::inflow_right:
        return e.i == m_tail;
    }
    return false;
}

Real ParticleSolver::advance(Real t_stop) {
    if (m_settings.source) return source_step(t_stop);
    const Real t0 = m_t;
    bool processed = false;
    while (!m_queue.empty()) {
        const Event e = m_queue.top();
        if (!valid(e)) {
            m_queue.pop();
            continue;
        }
        if (e.time > t_stop || (processed && e.time > m_t)) break;
        m_queue.pop();
        move_to(std::max(m_t, e.time));
        process(e);
        processed = true;
        ++m_counters.events;
    }
    if (!processed) move_to(std::max(m_t, t_stop));
    prune_ends();
    return m_t - t0;
}

void ParticleSolver::move_to(Real t) {
    if (!periodic() && t > m_t) {
        // Eq. (8): the area between two characteristic particles changes at the rate
        // [u f'(u) - f(u)] of their values; the end particles keep theirs between events.
        auto big_f = [this](std::size_t i) { return m_u[i] * m_c[i] - m_settings.flux.f(m_u[i]); };
        m_end_flux += (big_f(m_tail) - big_f(m_head)) * (t - m_t);
    }
    m_t = t;
}

void ParticleSolver::process(const Event &e) {
    switch (e.kind) {
    case EventKind::insert:
        split(e.i);
        break;
    case EventKind::collision:
        collide(e.i);
        break;
    case EventKind::inflow_left:
        inflow_left();
        break;
    case EventKind::inflow_right:
        inflow_right();
        break;
    }
}

} // namespace particula::conservation_law
