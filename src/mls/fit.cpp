#include "particula/mls/fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace particula::mls {

namespace {

template <int D>
void enumerate(int order, std::vector<std::array<int, D>> &out, std::vector<Real> &factorial) {
    // By total degree, and within a degree by decreasing exponent of x, then y: this puts
    // the value first, then d/dx, d/dy, d/dz, then xx, xy, xz, yy, yz, zz.
    for (int deg = 0; deg <= order; ++deg) {
        std::array<int, D> e{};
        auto rec = [&](auto &&self, int axis, int left) -> void {
            if (axis == D - 1) {
                e[std::size_t(axis)] = left;
                out.push_back(e);
                return;
            }
            for (int k = left; k >= 0; --k) {
                e[std::size_t(axis)] = k;
                self(self, axis + 1, left - k);
            }
        };
        rec(rec, 0, deg);
    }
    for (const auto &m : out) {
        Real f = 1;
        for (int k : m)
            for (int j = 2; j <= k; ++j) f *= Real(j);
        factorial.push_back(f);
    }
}

} // namespace

template <int D>
Fitter<D>::Fitter(FitOptions options) : m_options(options) {
    if (options.order < 1 || options.order > 3)
        throw InputError("mls: order must be 1, 2 or 3, got " + std::to_string(options.order));
    if (!(options.max_condition > 1)) throw InputError("mls: max_condition must exceed 1");
    m_np = mls::basis_size(D, options.order);
    enumerate<D>(options.order, m_exponents, m_factorial);
    PARTICULA_ASSERT(int(m_exponents.size()) == m_np);
}

template <int D>
void Fitter<D>::fit(std::span<const Vec<D>> offsets, Real radius, Stencil<D> &out) {
    const auto n = Eigen::Index(offsets.size());
    const Eigen::Index np = m_np;
    if (n < np)
        throw DegenerateNeighbourhood(
            "mls: an order " + std::to_string(m_options.order) + " fit in " + std::to_string(D) +
            "D needs at least " + std::to_string(m_np) + " neighbours, got " + std::to_string(n));
    if (!(radius > 0) || !std::isfinite(radius))
        throw DegenerateNeighbourhood("mls: support radius must be positive and finite, got " +
                                      std::to_string(radius));
    const Real inv_r = 1 / radius;
    m_a.resize(n, np);
    m_sqrt_w.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        Vec<D> xi = offsets[std::size_t(i)] * inv_r;
        const Real q = norm(xi);
        if (q > 1 + 1e-12)
            throw Error("mls: neighbour at scaled distance " + std::to_string(q) +
                        " lies outside the support radius");
        const Real sw = std::sqrt(m_options.weight(std::min(q, Real(1))));
        m_sqrt_w(i) = sw;
        std::array<std::array<Real, 4>, D> pw; // powers 0..3 of each coordinate
        for (int d = 0; d < D; ++d) {
            auto &p = pw[std::size_t(d)];
            p[0] = 1;
            for (int k = 1; k < 4; ++k) p[std::size_t(k)] = p[std::size_t(k - 1)] * xi[d];
        }
        for (Eigen::Index k = 0; k < np; ++k) {
            Real v = sw;
            for (int d = 0; d < D; ++d)
                v *= pw[std::size_t(d)][std::size_t(m_exponents[std::size_t(k)][std::size_t(d)])];
            m_a(i, k) = v;
        }
    }
    m_qr.compute(m_a);
    const auto &r = m_qr.matrixQR();
    const Real r0 = std::abs(r(0, 0));
    const Real rl = std::abs(r(np - 1, np - 1));
    const Real cond = rl > 0 ? r0 / rl : std::numeric_limits<Real>::infinity();
    if (m_qr.rank() < np || !(cond <= m_options.max_condition))
        throw DegenerateNeighbourhood("mls: degenerate neighbourhood for an order " +
                                      std::to_string(m_options.order) + " fit in " +
                                      std::to_string(D) + "D: " + std::to_string(n) +
                                      " neighbours, condition estimate " + std::to_string(cond) +
                                      " (limit " + std::to_string(m_options.max_condition) +
                                      "); use more neighbours, a larger radius or a lower order");

    // Coefficient operator C = P R^-1 Q1^T W^1/2, so that c = C u for any data u.
    m_q.setIdentity(n, np);
    m_q.applyOnTheLeft(m_qr.householderQ());
    Eigen::MatrixXd t = m_q.transpose();
    r.topLeftCorner(np, np).template triangularView<Eigen::Upper>().solveInPlace(t);
    const auto &perm = m_qr.colsPermutation().indices();
    m_c.resize(np, n);
    for (Eigen::Index k = 0; k < np; ++k) m_c.row(perm(k)) = t.row(k);
    m_c *= m_sqrt_w.asDiagonal();

    const int ops = m_options.order >= 2 ? 1 + D + D * (D + 1) / 2 : 1 + D;
    out.m_rows.resize(ops, n);
    for (int k = 0; k < ops; ++k) {
        const int deg = k == 0 ? 0 : (k <= D ? 1 : 2);
        const Real scale = m_factorial[std::size_t(k)] * std::pow(inv_r, deg);
        out.m_rows.row(k) = scale * m_c.row(k);
    }
    out.m_order = m_options.order;
    out.m_radius = radius;
    out.m_condition = cond;
}

template <int D>
Real support_radius(std::span<const Vec<D>> offsets, Real factor) {
    Real r2 = 0;
    for (const auto &o : offsets) r2 = std::max(r2, norm2(o));
    return factor * std::sqrt(r2);
}

template class Fitter<1>;
template class Fitter<2>;
template class Fitter<3>;
template Real support_radius<1>(std::span<const Vec<1>>, Real);
template Real support_radius<2>(std::span<const Vec<2>>, Real);
template Real support_radius<3>(std::span<const Vec<3>>, Real);

} // namespace particula::mls
