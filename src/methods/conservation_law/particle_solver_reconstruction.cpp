// The merge treatment's output: each shock particle with a compressive neighbourhood is
// replaced by a jump at the position that keeps the area (Sect. 5 of Farjoun-Seibold).
#include "particula/methods/conservation_law/particle_solver.hpp"

namespace particula::conservation_law {

std::vector<Node> ParticleSolver::merge_reconstruction() const {
    const flux::Flux &f = m_settings.flux;
    std::vector<Node> nodes;
    std::vector<char> flags;
    chain(nodes, flags);
    std::vector<Node> out;
    out.reserve(nodes.size() + nodes.size() / 4);
    for (std::size_t k = 0; k < nodes.size(); ++k) {
        if (flags[k] && k > 0 && k + 1 < nodes.size()) {
            // Shock location (Sect. 5): replace (x2, u2) by a jump from u1 to u3 at the x that
            // keeps the area over [x1, x3].
            const Node l = out.back(), m = nodes[k], r = nodes[k + 1];
            if (f.df(l.u) > f.df(r.u) && l.u != r.u && l.x <= m.x && m.x <= r.x) {
                const Real a =
                    (m.x - l.x) * f.average(l.u, m.u) + (r.x - m.x) * f.average(m.u, r.u);
                const Real xs = (a + l.x * l.u - r.x * r.u) / (l.u - r.u);
                if (xs >= l.x && xs <= r.x) {
                    out.push_back({xs, l.u});
                    out.push_back({xs, r.u});
                    continue;
                }
            }
        }
        out.push_back(nodes[k]);
    }
    return out;
}

} // namespace particula::conservation_law
