// The SPH interpolant at arbitrary points: one cell-list query per point, the plain sums and
// the moments of the corrected forms in one pass (see interpolant.hpp).
#include "particula/methods/sph/interpolant.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include "particula/core/error.hpp"
#include "particula/neighbours/cell_list.hpp"

namespace particula::sph {

namespace {

/// Solves the (N x N) system a y = b in place by Gaussian elimination with partial pivoting;
/// false when a pivot falls below `tiny` times the largest diagonal entry (singular).
template <int N>
bool solve_small(std::array<std::array<Real, N>, N> &a, std::array<Real, N> &b) {
    Real scale = 0;
    for (int r = 0; r < N; ++r) scale = std::max(scale, std::abs(a[r][r]));
    const Real tiny = 1e-12 * scale;
    for (int col = 0; col < N; ++col) {
        int piv = col;
        for (int r = col + 1; r < N; ++r)
            if (std::abs(a[r][col]) > std::abs(a[piv][col])) piv = r;
        if (!(std::abs(a[piv][col]) > tiny)) return false;
        std::swap(a[piv], a[col]);
        std::swap(b[piv], b[col]);
        for (int r = col + 1; r < N; ++r) {
            const Real f = a[r][col] / a[col][col];
            for (int c = col; c < N; ++c) a[r][c] -= f * a[col][c];
            b[r] -= f * b[col];
        }
    }
    for (int r = N - 1; r >= 0; --r) {
        for (int c = r + 1; c < N; ++c) b[r] -= a[r][c] * b[c];
        b[r] /= a[r][r];
    }
    return true;
}

/// The sums at one point: plain value and gradient, sum V W and its gradient, and the moments
/// of the linear fit in the scaled offsets s = (x_i - x) / scale.
template <int D>
struct PointSums {
    Real f = 0, w = 0;
    Vec<D> grad_f{}, grad_w{};
    std::array<std::array<Real, D + 1>, D + 1> moments{};
    std::array<Real, D + 1> rhs{};
};

template <int D, class K>
PointSums<D> point_sums(const neighbours::CellList<D> &grid, const ParticleCloud<D> &cloud,
                        std::span<const Real> f, const Vec<D> &x, Real radius, Real scale) {
    PointSums<D> s;
    const Real support2 = K::support * K::support;
    grid.for_each_neighbour(x, radius, [&](std::size_t j, const Vec<D> &dx, Real r2) {
        const Real h = cloud.h[j];
        if (r2 >= support2 * h * h) return;
        const Real r = std::sqrt(r2);
        const Real vol = cloud.m[j] / cloud.rho[j];
        const Real w = vol * K::w(r, h);
        const Vec<D> gw = (vol * K::grad_factor(r, h)) * dx; // grad_x W(x - x_j)
        s.f += f[j] * w;
        s.w += w;
        s.grad_f += f[j] * gw;
        s.grad_w += gw;
        std::array<Real, D + 1> p{};
        p[0] = 1;
        for (int a = 0; a < D; ++a) p[std::size_t(a) + 1] = -dx[a] / scale;
        for (std::size_t r0 = 0; r0 <= std::size_t(D); ++r0) {
            s.rhs[r0] += w * f[j] * p[r0];
            for (std::size_t c = 0; c <= std::size_t(D); ++c) s.moments[r0][c] += w * p[r0] * p[c];
        }
    });
    return s;
}

template <int D, class K>
Interpolated<D> interpolate_with(const ParticleCloud<D> &cloud, std::span<const Real> f,
                                 std::span<const Vec<D>> points, InterpolantForm form) {
    Interpolated<D> out;
    out.value.resize(points.size());
    out.gradient.resize(points.size());
    const std::size_t n = cloud.x.size();
    if (n == 0) return out;
    const Real hmax = *std::max_element(cloud.h.begin(), cloud.h.end());
    const Real radius = K::support * hmax;
    neighbours::CellList<D> grid;
    grid.build(cloud.x, cloud.box, radius);
    const Real nan = std::numeric_limits<Real>::quiet_NaN();
    for (std::size_t k = 0; k < points.size(); ++k) {
        PointSums<D> s = point_sums<D, K>(grid, cloud, f, points[k], radius, hmax);
        Real &value = out.value[k];
        Vec<D> &grad = out.gradient[k];
        if (form == InterpolantForm::plain) {
            value = s.f;
            grad = s.grad_f;
        } else if (form == InterpolantForm::shepard) {
            value = s.w > 0 ? s.f / s.w : nan;
            grad = s.w > 0 ? (s.grad_f - value * s.grad_w) / s.w : Vec<D>::filled(nan);
        } else if (solve_small<D + 1>(s.moments, s.rhs)) {
            value = s.rhs[0];
            for (int a = 0; a < D; ++a) grad[a] = s.rhs[std::size_t(a) + 1] / hmax;
        } else {
            value = nan;
            grad = Vec<D>::filled(nan);
        }
    }
    return out;
}

} // namespace

template <int D>
Interpolated<D> interpolate(kernels::KernelKind kernel, const ParticleCloud<D> &cloud,
                            std::span<const Real> f, std::span<const Vec<D>> points,
                            InterpolantForm form) {
    const std::size_t n = cloud.x.size();
    if (cloud.m.size() != n || cloud.rho.size() != n || cloud.h.size() != n || f.size() != n)
        throw InputError("sph interpolant: particle arrays of different lengths");
    return kernels::with_kernel<D>(
        kernel, [&](auto k) { return interpolate_with<D, decltype(k)>(cloud, f, points, form); });
}

template Interpolated<1> interpolate<1>(kernels::KernelKind, const ParticleCloud<1> &,
                                        std::span<const Real>, std::span<const Vec<1>>,
                                        InterpolantForm);
template Interpolated<2> interpolate<2>(kernels::KernelKind, const ParticleCloud<2> &,
                                        std::span<const Real>, std::span<const Vec<2>>,
                                        InterpolantForm);
template Interpolated<3> interpolate<3>(kernels::KernelKind, const ParticleCloud<3> &,
                                        std::span<const Real>, std::span<const Vec<3>>,
                                        InterpolantForm);

} // namespace particula::sph
