#pragma once
// Weighted moving-least-squares (MLS) fits of polynomial order 1-3 in 1, 2 and 3 dimensions,
// returned as reusable stencil weights for the value, the gradient and the second derivatives
// at the centre point:  D^a u(x0) ~ sum_i w_i^a u_i.
//
// Recipe (Mirzaei, Schaback & Dehghan, IMA J. Numer. Anal. 32 (2012) 983; the GMLS form of
// Kuberry, Bosler & Trask, Compadre Toolkit, DOI 10.11578/dc.20190411.1): monomials in the
// shifted and scaled coordinates xi = (x - x0)/R, so that the conditioning does not depend on
// the spacing; the weighted problem min |W^1/2 (P c - u)| solved by column-pivoted Householder
// QR of W^1/2 P (never the normal equations, which square the condition number); rank and a
// condition estimate are checked, so that a degenerate neighbourhood is an error and never a
// silent garbage fit.
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include <Eigen/Dense>

#include "particula/core/error.hpp"
#include "particula/core/vec.hpp"
#include "particula/mls/weight.hpp"

namespace particula::mls {

/// Too few neighbours, or neighbours in degenerate position (collinear in 2D, ...).
class DegenerateNeighbourhood : public RunError {
public:
    using RunError::RunError;
};

/// Number of monomials of degree <= order in `dim` variables.
constexpr int basis_size(int dim, int order) {
    int n = 1; // C(dim + order, dim)
    for (int i = 1; i <= dim; ++i) n = n * (order + i) / i;
    return n;
}

/// Index of the second derivative d^2/dx_a dx_b (a <= b) among the D(D+1)/2 of them, in the
/// order xx, xy, xz, yy, yz, zz.
constexpr int second_index(int dim, int a, int b) {
    if (a > b) {
        const int t = a;
        a = b;
        b = t;
    }
    return a * dim - a * (a - 1) / 2 + (b - a);
}

struct FitOptions {
    int order = 2;
    Weight weight = Weight::wendland();
    /// Largest accepted estimate of cond(W^1/2 P) in the scaled basis: beyond it the fit would
    /// lose more than half of the digits, so it is reported instead.
    Real max_condition = 1e8;
};

/// Stencil weights at one centre, for the neighbours in the order they were given.
template <int D>
class Stencil {
public:
    std::size_t size() const { return std::size_t(m_rows.cols()); }
    int order() const { return m_order; }
    Real radius() const { return m_radius; }
    /// The estimate |R_00| / |R_pp| of the condition number of the scaled weighted problem.
    Real condition() const { return m_condition; }

    std::span<const Real> value() const { return row(0); }
    std::span<const Real> gradient(int axis) const { return row(1 + axis); }
    /// Requires order >= 2.
    std::span<const Real> second(int a, int b) const {
        if (m_order < 2) throw Error("mls: second derivatives need an order >= 2 fit");
        return row(1 + D + second_index(D, a, b));
    }

    /// sum_i w_i u_i for the given weights.
    static Real apply(std::span<const Real> w, std::span<const Real> u) {
        PARTICULA_ASSERT(w.size() == u.size());
        Real s = 0;
        for (std::size_t i = 0; i < w.size(); ++i) s += w[i] * u[i];
        return s;
    }

private:
    template <int>
    friend class Fitter;
    std::span<const Real> row(int r) const {
        return {m_rows.data() + std::size_t(r) * size(), size()};
    }
    /// Rows: value, D gradient components, D(D+1)/2 second derivatives (order >= 2).
    Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m_rows;
    int m_order = 0;
    Real m_radius = 0;
    Real m_condition = 0;
};

/// Builds stencils; keeps its work arrays between calls, so that one Fitter per thread fits
/// many centres without allocating.
template <int D>
class Fitter {
public:
    explicit Fitter(FitOptions options = {});

    const FitOptions &options() const { return m_options; }
    int basis_size() const { return m_np; }
    /// Fewest neighbours a fit accepts (the dimension of the polynomial space).
    std::size_t min_neighbours() const { return std::size_t(m_np); }

    /// Fit at the centre x0 from the offsets x_i - x0 of its neighbours (the centre itself
    /// included, offset zero, where it belongs to the set), with support radius `radius`:
    /// every offset must satisfy |x_i - x0| <= radius.  Throws DegenerateNeighbourhood.
    void fit(std::span<const Vec<D>> offsets, Real radius, Stencil<D> &out);
    Stencil<D> fit(std::span<const Vec<D>> offsets, Real radius) {
        Stencil<D> s;
        fit(offsets, radius, s);
        return s;
    }

private:
    FitOptions m_options;
    int m_np = 0;
    std::vector<std::array<int, D>> m_exponents; ///< monomials, by increasing degree
    std::vector<Real> m_factorial;               ///< prod_k e_k! of each monomial
    Eigen::MatrixXd m_a;                         ///< W^1/2 P
    Eigen::VectorXd m_sqrt_w;
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> m_qr;
    Eigen::MatrixXd m_q;
    Eigen::MatrixXd m_c; ///< coefficient operator (np x n)
};

/// A radius for a fit over `offsets`: `factor` times the largest distance (factor > 1 keeps
/// the farthest neighbour at a positive weight).
template <int D>
Real support_radius(std::span<const Vec<D>> offsets, Real factor);

extern template class Fitter<1>;
extern template class Fitter<2>;
extern template class Fitter<3>;

} // namespace particula::mls
