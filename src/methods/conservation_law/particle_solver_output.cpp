// What the solver shows: the particles in position order with their shock flags, and the
// single-valued solution on [lo, hi] with the shocks located by the treatment in use.
#include "particula/methods/conservation_law/particle_solver.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace particula::conservation_law {

Real area(const flux::Flux &flux, const std::vector<Node> &nodes) {
    Real s = 0;
    for (std::size_t k = 0; k + 1 < nodes.size(); ++k)
        if (nodes[k + 1].x != nodes[k].x)
            s += (nodes[k + 1].x - nodes[k].x) * flux.average(nodes[k].u, nodes[k + 1].u);
    return s;
}

std::vector<Node> ParticleSolver::clip(const std::vector<Node> &nodes) const {
    const flux::Flux &f = m_settings.flux;
    const Real lo = m_settings.lo, hi = m_settings.hi;
    std::vector<Node> out;
    if (nodes.empty()) return out;
    auto push = [&](Node n) {
        if (out.empty() || out.back().x != n.x || out.back().u != n.u) out.push_back(n);
    };
    if (nodes.front().x >= lo) push({lo, nodes.front().u});
    for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
        const Node a = nodes[k], b = nodes[k + 1];
        if (b.x < lo) continue;
        if (a.x > hi) break;
        push(a.x < lo ? Node{lo, f.interpolant(lo, a.x, a.u, b.x, b.u)} : a);
        push(b.x > hi ? Node{hi, f.interpolant(hi, a.x, a.u, b.x, b.u)} : b);
    }
    if (nodes.back().x <= hi) push({hi, nodes.back().u});
    return out;
}

std::vector<Node> ParticleSolver::reconstruction() const { return clip(located_solution()); }

ParticleSolver::Particles ParticleSolver::particles() const {
    Particles out;
    const std::vector<std::size_t> order = chain_order();
    const std::vector<Real> flags = shock_flags(order);
    for (std::size_t r = 0; r < order.size(); ++r) {
        const std::size_t i = order[r];
        Real x = pos(i);
        if (periodic()) {
            x -= period() * std::floor((x - m_settings.lo) / period());
            if (x >= m_settings.hi) x = m_settings.lo;
        }
        out.x.push_back(x);
        out.u.push_back(is_shock(i) ? Real(0.5) * (u_left(i) + u_right(i)) : m_u[i]);
        out.shock.push_back(flags[r]);
        out.id.push_back(m_id[i]);
    }
    if (periodic()) {
        // Rotate so that positions increase from lo.
        std::vector<std::size_t> idx(out.x.size());
        std::iota(idx.begin(), idx.end(), 0);
        std::stable_sort(idx.begin(), idx.end(),
                         [&](std::size_t a, std::size_t b) { return out.x[a] < out.x[b]; });
        Particles sorted;
        for (std::size_t k : idx) {
            sorted.x.push_back(out.x[k]);
            sorted.u.push_back(out.u[k]);
            sorted.shock.push_back(out.shock[k]);
            sorted.id.push_back(out.id[k]);
        }
        return sorted;
    }
    return out;
}

} // namespace particula::conservation_law
