#include "particula/methods/finite_volume/solver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include <fmt/format.h>

#include "particula/core/error.hpp"
#include "particula/core/error_norms.hpp"
#include "particula/core/quadrature.hpp"

namespace particula::finite_volume {

namespace {

Real minmod(Real a, Real b) {
    if (a * b <= 0) return 0;
    return a > 0 ? std::min(a, b) : std::max(a, b);
}

// Average of g over [l, r] split at the points in `cuts`.
template <class G>
Real cell_average(G g, Real l, Real r, const std::vector<Real> &cuts) {
    Real s = 0, a = l;
    auto piece = [&](Real x0, Real x1) { s += integrate_gauss8(x0, x1, g); };
    for (Real c : cuts) {
        if (c <= a || c >= r) continue;
        piece(a, c);
        a = c;
    }
    piece(a, r);
    return s / (r - l);
}

} // namespace

FvSolver::FvSolver(exact::ScalarProblem problem, std::size_t cells, Limiter limiter, Real cfl)
    : m_problem(std::move(problem)), m_limiter(limiter), m_cfl(cfl) {
    if (cells < 4) throw InputError("finite volume: at least 4 cells");
    if (!(cfl > 0 && cfl <= 1)) throw InputError("finite volume: the CFL number must be in (0, 1]");
    m_dx = m_problem.length() / Real(cells);
    m_u.resize(cells);
    for (std::size_t i = 0; i < cells; ++i) {
        const Real l = m_problem.xmin + Real(i) * m_dx;
        m_u[i] = cell_average(m_problem.u0, l, l + m_dx, m_problem.jumps);
        if (!std::isfinite(m_u[i]))
            throw InputError(fmt::format("finite volume: initial data not finite in cell {}", i));
    }
}

Real FvSolver::slope(Real a, Real b) const {
    switch (m_limiter) {
    case Limiter::none:
        return 0;
    case Limiter::minmod:
        return minmod(a, b);
    case Limiter::mc:
        return minmod(Real(0.5) * (a + b), 2 * minmod(a, b));
    }
    return 0;
}

Real FvSolver::rhs(const std::vector<Real> &u, std::vector<Real> &dudt) {
    const std::size_t n = u.size();
    const flux::Flux &f = m_problem.flux;
    // Two ghost cells per side.
    m_ext.resize(n + 4);
    for (std::size_t i = 0; i < n; ++i) m_ext[i + 2] = u[i];
    if (m_problem.periodic()) {
        m_ext[0] = u[n - 2];
        m_ext[1] = u[n - 1];
        m_ext[n + 2] = u[0];
        m_ext[n + 3] = u[1];
    } else {
        const Real l =
            m_problem.left == exact::ScalarBoundary::inflow ? m_problem.left_value : u[0];
        const Real r =
            m_problem.right == exact::ScalarBoundary::inflow ? m_problem.right_value : u[n - 1];
        m_ext[0] = m_ext[1] = l;
        m_ext[n + 2] = m_ext[n + 3] = r;
    }
    // Face k between extended cells k+1 and k+2 (k = 0..n): physical faces x_{k}.
    m_face.resize(n + 1);
    Real sl = slope(m_ext[1] - m_ext[0], m_ext[2] - m_ext[1]);
    for (std::size_t k = 0; k <= n; ++k) {
        const std::size_t c = k + 1; // cell left of the face in m_ext
        const Real sr = slope(m_ext[c + 1] - m_ext[c], m_ext[c + 2] - m_ext[c + 1]);
        const Real ul = m_ext[c] + Real(0.5) * sl;
        const Real ur = m_ext[c + 1] - Real(0.5) * sr;
        m_face[k] = f.godunov(ul, ur);
        sl = sr;
    }
    dudt.resize(n);
    for (std::size_t i = 0; i < n; ++i) dudt[i] = -(m_face[i + 1] - m_face[i]) / m_dx;
    return m_problem.periodic() ? 0 : m_face[0] - m_face[n];
}

Real FvSolver::step(Real t_stop) {
    const flux::Flux &f = m_problem.flux;
    Real smax = 0, umin = m_u.front(), umax = m_u.front();
    for (Real v : m_u) {
        smax = std::max(smax, std::abs(f.df(v)));
        umin = std::min(umin, v);
        umax = std::max(umax, v);
    }
    // Riemann fans between cells reach speeds no cell carries (Buckley-Leverett: f' = 0 at both
    // 0 and 1), so take the maximum over the whole data range too.
    for (int k = 1; k < 64; ++k)
        smax = std::max(smax, std::abs(f.df(umin + (umax - umin) * k / 64)));
    if (!std::isfinite(smax))
        throw RunError(fmt::format("finite volume: non-finite state at t = {}", m_t));
    Real dt = smax > 0 ? m_cfl * m_dx / smax : t_stop - m_t;
    if (m_t + dt >= t_stop || smax == 0) dt = t_stop - m_t;
    const std::size_t n = m_u.size();
    const Real in1 = rhs(m_u, m_k1);
    m_stage.resize(n);
    for (std::size_t i = 0; i < n; ++i) m_stage[i] = m_u[i] + dt * m_k1[i];
    const Real in2 = rhs(m_stage, m_k2);
    for (std::size_t i = 0; i < n; ++i) m_u[i] = Real(0.5) * (m_u[i] + m_stage[i] + dt * m_k2[i]);
    m_inflow += Real(0.5) * dt * (in1 + in2);
    m_t = m_t + dt >= t_stop ? t_stop : m_t + dt;
    ++m_steps;
    return dt;
}

Real FvSolver::mass() const {
    Real s = 0;
    for (Real v : m_u) s += v;
    return s * m_dx;
}

FieldError FvSolver::error() const {
    ErrorNorms e("u");
    if (!m_problem.has_exact()) {
        // No exact solution: norms that pass no tolerance rather than zeros.
        e.add(std::numeric_limits<Real>::quiet_NaN(), m_dx);
        return e.result();
    }
    const std::vector<Real> shocks = m_problem.exact_shocks(m_t);
    const Real t = m_t;
    auto g = [&](Real x) { return m_problem.exact(x, t); };
    for (std::size_t i = 0; i < m_u.size(); ++i) {
        const Real l = m_problem.xmin + Real(i) * m_dx;
        e.add(m_u[i] - cell_average(g, l, l + m_dx, shocks), m_dx);
    }
    return e.result();
}

void FvSolver::save_state(io::StateWriter &w) const {
    w.array("finite_volume.u", m_u);
    w.value("finite_volume.time", m_t);
    w.value("finite_volume.inflow", m_inflow);
    w.value("finite_volume.steps", m_steps);
}

void FvSolver::load_state(io::StateReader &r) {
    r.array_into("finite_volume.u", m_u, m_u.size());
    m_t = r.value<Real>("finite_volume.time");
    m_inflow = r.value<Real>("finite_volume.inflow");
    m_steps = r.value<std::size_t>("finite_volume.steps");
}

} // namespace particula::finite_volume
