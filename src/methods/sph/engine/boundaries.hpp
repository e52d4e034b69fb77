#pragma once
// Per-axis boundaries of the SPH box: periodic wrap, reflecting walls made of mirror particles
// (ghosts), or open.
#include <array>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <vector>

#include "engine/particles.hpp"
#include "particula/core/box.hpp"
#include "particula/methods/sph/settings.hpp"

namespace particula::sph::engine {

template <int D>
class Boundaries {
public:
    Boundaries(const Box<D> &box, const std::array<Boundary, D> &kinds)
        : m_box(box), m_kinds(kinds) {}

    bool has_walls() const {
        bool walls = false;
        for (auto b : m_kinds) walls = walls || b == Boundary::wall;
        return walls;
    }

    /// Whether axis a is bounded by reflecting walls.
    bool wall(int a) const { return m_kinds[std::size_t(a)] == Boundary::wall; }

    /// A particle that crossed a wall is reflected back with its normal velocity reversed
    /// (only happens with steps too large for the wall pressure to act); then the periodic wrap.
    void reflect(Vec<D> &x, Vec<D> &v, Vec<D> &vh) const {
        for (int a = 0; a < D; ++a) {
            if (m_kinds[std::size_t(a)] != Boundary::wall) continue;
            if (x[a] < m_box.lo[a]) {
                x[a] = 2 * m_box.lo[a] - x[a];
                v[a] = -v[a];
                vh[a] = -vh[a];
            } else if (x[a] >= m_box.hi[a]) {
                x[a] = 2 * m_box.hi[a] - x[a];
                v[a] = -v[a];
                vh[a] = -vh[a];
            }
        }
        x = m_box.wrap(x);
    }

    /// Mirror particles across the reflecting walls: every particle (real or earlier mirror)
    /// within `reach` of a wall gets an image with the normal velocity reversed; source[g] is
    /// the real particle behind entry g.  The columns with role ghost_on_make are copied.
    void make_ghosts(Particles<D> &p, std::size_t n, Real reach,
                     std::vector<std::size_t> &source) const {
        drop_ghosts(p, n);
        source.resize(n);
        std::iota(source.begin(), source.end(), std::size_t(0));
        for (int a = 0; a < D; ++a) {
            if (m_kinds[std::size_t(a)] != Boundary::wall) continue;
            const std::size_t count = p.x.size();
            for (std::size_t i = 0; i < count; ++i) {
                for (int side = 0; side < 2; ++side) {
                    const Real wall = side == 0 ? m_box.lo[a] : m_box.hi[a];
                    if (std::abs(p.x[i][a] - wall) >= reach) continue;
                    Vec<D> xg = p.x[i];
                    Vec<D> vg = p.v[i];
                    xg[a] = 2 * wall - xg[a];
                    vg[a] = -vg[a];
                    p.x.push_back(xg);
                    p.v.push_back(vg);
                    source.push_back(source[i]);
                }
            }
        }
        copy_to_ghosts<ghost_on_make>(p, n, source);
    }

private:
    Box<D> m_box;
    std::array<Boundary, D> m_kinds;
};

} // namespace particula::sph::engine
