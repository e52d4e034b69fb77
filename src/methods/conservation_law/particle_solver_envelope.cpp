// The track treatment's output: along the folded chain G(x) = int u dx is the cumulative signed
// area, which equals the Lax-Oleinik functional at the particles' feet; the entropy solution is
// the lower envelope of the branches of G (the upper one for a concave flux), built in one
// sweep since the minimising foot is monotone in x.  Its branch switches are the shocks, and the
// particles off the envelope are the ones the shocks have overtaken.
#include "particula/methods/conservation_law/particle_solver.hpp"

#include <algorithm>
#include <cmath>

namespace particula::conservation_law {

namespace {

class Envelope {
public:
    Envelope(const flux::Flux &f, const std::vector<Node> &nodes, Real sigma)
        : m_f(f), m_nodes(nodes), m_G(nodes.size(), 0), m_sigma(sigma) {
        // G along the chain: the cumulative signed area (Lax-Oleinik functional at the nodes).
        for (std::size_t k = 0; k + 1 < nodes.size(); ++k)
            m_G[k + 1] =
                m_G[k] + (nodes[k + 1].x - nodes[k].x) * f.average(nodes[k].u, nodes[k + 1].u);
    }

    /// Sweep segment s (from node s to node s + 1) into the envelope.
    void add(std::size_t s) {
        const Real x0 = m_nodes[s].x, x1 = m_nodes[s + 1].x;
        if (!(x1 > x0)) return; // backward or vertical: a hidden branch or a jump
        std::vector<Piece> &env = m_env;
        if (env.empty() || x0 >= env.back().xb) {
            env.push_back({s, env.empty() ? x0 : std::max(x0, env.back().xb), x1});
            return;
        }
        const Real end = env.back().xb;
        const Real xe = std::min(x1, end);
        std::size_t pe = env.size() - 1;
        while (pe > 0 && env[pe].xa > xe) --pe;
        if (g(s, xe) - g(env[pe].seg, xe) > 0) {
            // Above the envelope all along the overlap: hidden there.
            if (x1 > end) env.push_back({s, end, x1});
            return;
        }
        env.resize(pe + 1);
        env.back().xb = xe;
        Real xs = x0;
        while (!env.empty()) {
            Piece &p = env.back();
            const Real left = std::max(p.xa, x0);
            if (g(s, left) - g(p.seg, left) <= 0) {
                if (p.xa > x0) {
                    env.pop_back();
                    continue;
                }
                p.xb = x0;
                xs = x0;
                break;
            }
            xs = bisect(s, p.seg, left, p.xb);
            p.xb = xs;
            break;
        }
        while (!env.empty() && env.back().xb <= env.back().xa && env.back().xa >= xs)
            env.pop_back();
        env.push_back({s, xs, x1});
    }

    /// The envelope as nodes of a piecewise solution.
    std::vector<Node> nodes() const {
        std::vector<Node> out;
        out.reserve(2 * m_env.size());
        for (const Piece &p : m_env) {
            if (!(p.xb >= p.xa)) continue;
            const Node a{p.xa, value(p.seg, p.xa)}, b{p.xb, value(p.seg, p.xb)};
            if (out.empty() || out.back().x != a.x || out.back().u != a.u) out.push_back(a);
            out.push_back(b);
        }
        return out;
    }

private:
    struct Piece {
        std::size_t seg;
        Real xa, xb;
    };

    const flux::Flux &m_f;
    const std::vector<Node> &m_nodes;
    std::vector<Real> m_G;
    Real m_sigma; // concave flux: -1, for the upper envelope
    std::vector<Piece> m_env;

    Real value(std::size_t s, Real x) const {
        const std::vector<Node> &n = m_nodes;
        return m_f.interpolant(x, n[s].x, n[s].u, n[s + 1].x, n[s + 1].u);
    }
    Real g(std::size_t s, Real x) const {
        return m_sigma * (m_G[s] + (x - m_nodes[s].x) * m_f.average(m_nodes[s].u, value(s, x)));
    }
    /// The crossing of the branches s and e in [l, r], where d(l) > 0 >= d(r), d = G_s - G_e.
    Real bisect(std::size_t s, std::size_t e, Real l, Real r) const {
        for (int it = 0; it < 200; ++it) {
            const Real m = Real(0.5) * (l + r);
            if (m <= l || m >= r) break;
            if (g(s, m) - g(e, m) > 0)
                l = m;
            else
                r = m;
        }
        return Real(0.5) * (l + r);
    }
};

} // namespace

std::vector<Node> ParticleSolver::track_reconstruction() const {
    std::vector<Node> nodes;
    std::vector<char> flags;
    chain(nodes, flags);
    Envelope envelope(m_settings.flux, nodes, m_convex ? 1 : -1);
    for (std::size_t s = 0; s + 1 < nodes.size(); ++s) envelope.add(s);
    return envelope.nodes();
}

std::vector<Real> ParticleSolver::hidden_flags(const std::vector<std::size_t> &order) const {
    // Overtaken particles lie above (convex) the reconstructed solution's primitive; a
    // particle is visible when the reconstruction passes through it.
    std::vector<Real> hidden(order.size(), 0);
    const std::vector<Node> rec = reconstruction();
    for (std::size_t r = 0; r < order.size(); ++r) {
        Real x = pos(order[r]);
        if (periodic()) x -= period() * std::floor((x - m_settings.lo) / period());
        const auto it = std::lower_bound(rec.begin(), rec.end(), x,
                                         [](const Node &n, Real v) { return n.x < v; });
        bool on = false;
        for (auto jt = it; jt != rec.end() && jt->x == x && !on; ++jt) on = jt->u == m_u[order[r]];
        if (!on && it != rec.begin() && it != rec.end()) {
            const auto a = *(it - 1), b = *it;
            const Real v = m_settings.flux.interpolant(x, a.x, a.u, b.x, b.u);
            on = std::abs(v - m_u[order[r]]) <= 1e-9 * (1 + std::abs(v));
        }
        hidden[r] = on ? 0 : 1;
    }
    return hidden;
}

} // namespace particula::conservation_law
