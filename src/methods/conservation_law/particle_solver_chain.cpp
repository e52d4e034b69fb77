// The particles' storage and their links: slots reused through a free list, a doubly linked
// chain (a ring when periodic), and the walks along it.
#include "particula/methods/conservation_law/particle_solver.hpp"

#include <cmath>
#include <utility>

namespace particula::conservation_law {

std::size_t ParticleSolver::new_slot() {
    std::size_t i;
    if (!m_free.empty()) {
        i = m_free.back();
        m_free.pop_back();
    } else {
        i = m_X.size();
        m_X.push_back(0);
        m_u.push_back(0);
        m_c.push_back(0);
        m_next.push_back(none);
        m_prev.push_back(none);
        m_version.push_back(0);
        m_alive.push_back(0);
        m_shock.push_back(0);
        m_kind.push_back(0);
        m_sp.emplace_back();
        m_sx.push_back(0);
        m_sx_t.push_back(0);
        m_sx_epoch.push_back(0);
        m_id.push_back(0);
    }
    m_next[i] = m_prev[i] = none;
    m_alive[i] = 1;
    m_shock[i] = 0;
    m_kind[i] = 0;
    m_id[i] = m_next_id++;
    ++m_version[i];
    ++m_count;
    return i;
}

void ParticleSolver::set_state(std::size_t i, Real x, Real u) {
    m_u[i] = u;
    m_c[i] = m_settings.flux.df(u);
    m_X[i] = x - m_c[i] * m_t;
    touch(i);
}

void ParticleSolver::erase(std::size_t i) {
    const std::size_t p = m_prev[i], n = m_next[i];
    // A pair event stays valid while both particles keep their state and stay neighbours
    // (checked through m_next), so relinking touches nobody else.
    if (p != none) m_next[p] = n;
    if (n != none) m_prev[n] = p;
    if (i == m_head) m_head = n;
    if (i == m_tail) m_tail = p;
    m_alive[i] = 0;
    touch(i);
    m_free.push_back(i);
    --m_count;
}

std::size_t ParticleSolver::insert_after(std::size_t i, Real x, Real u) {
    const std::size_t n = m_next[i];
    const std::size_t k = new_slot();
    set_state(k, x, u);
    m_prev[k] = i;
    m_next[k] = n;
    m_next[i] = k;
    if (n != none) m_prev[n] = k;
    if (i == m_tail) m_tail = k;
    return k;
}

std::size_t ParticleSolver::insert_first(Real x, Real u) {
    const std::size_t first = m_head;
    const std::size_t k = new_slot();
    set_state(k, x, u);
    m_next[k] = first;
    m_prev[first] = k;
    m_head = k;
    return k;
}

std::vector<std::size_t> ParticleSolver::chain_order() const {
    std::vector<std::size_t> order;
    order.reserve(m_count);
    for (std::size_t i = m_head;;) {
        order.push_back(i);
        i = m_next[i];
        if (i == none || i == m_head) break;
    }
    return order;
}

Real ParticleSolver::chain_area() const {
    const flux::Flux &f = m_settings.flux;
    Real s = 0;
    for (std::size_t i = m_head;;) {
        if (!has_next(i)) break;
        const std::size_t j = m_next[i];
        s += (pos_next(i) - pos(i)) * f.average(u_right(i), u_left(j));
        i = j;
        if (i == m_head) break;
    }
    return s;
}

Real ParticleSolver::total_variation() const {
    Real s = 0;
    for (std::size_t i = m_head;;) {
        if (!has_next(i)) break;
        const std::size_t j = m_next[i];
        s +=
            std::abs(u_left(j) - u_right(i)) + (is_shock(j) ? std::abs(u_right(j) - u_left(j)) : 0);
        i = j;
        if (i == m_head) break;
    }
    return s;
}

void ParticleSolver::chain(std::vector<Node> &nodes, std::vector<char> &flags) const {
    nodes.clear();
    flags.clear();
    std::vector<Node> ring;
    std::vector<char> ring_flags;
    ring.reserve(m_count);
    for (std::size_t i = m_head;;) {
        // A shock particle is a jump of its two states, already located: flag 0.
        if (is_shock(i)) {
            ring.push_back({pos(i), u_left(i)});
            ring_flags.push_back(0);
        }
        ring.push_back({pos(i), u_right(i)});
        ring_flags.push_back(is_shock(i) ? 0 : m_shock[i]);
        i = m_next[i];
        if (i == none || i == m_head) break;
    }
    if (!periodic()) {
        nodes = std::move(ring);
        flags = std::move(ring_flags);
        return;
    }
    const Real L = period();
    const Real shift = L * std::floor((ring.front().x - m_settings.lo) / L);
    nodes.reserve(3 * ring.size() + 1);
    for (int k = -1; k <= 1; ++k) {
        for (std::size_t r = 0; r < ring.size(); ++r) {
            nodes.push_back({ring[r].x - shift + Real(k) * L, ring[r].u});
            flags.push_back(ring_flags[r]);
        }
    }
    nodes.push_back({ring.front().x - shift + 2 * L, ring.front().u});
    flags.push_back(ring_flags.front());
}

} // namespace particula::conservation_law
