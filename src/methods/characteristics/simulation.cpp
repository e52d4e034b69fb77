// Characteristic particles for the continuity equation; see simulation.hpp.
#include "particula/methods/characteristics/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

#include <fmt/format.h>

#include "particula/core/error.hpp"
#include "particula/core/error_norms.hpp"
#include "particula/io/state.hpp"

namespace particula::characteristics {

namespace {

constexpr std::size_t curve_points = 400;

Real wrap(const Domain &d, Real x) {
    if (!d.periodic) return x;
    const Real L = d.length();
    Real y = x - d.xmin;
    y -= L * std::floor(y / L);
    if (y >= L) y -= L; // floor rounding just below a multiple of L
    return d.xmin + y;
}

// Voronoi lengths of sorted positions.  Periodic: neighbours across the ends are the images
// shifted by L.  Open: `lo`/`hi` bound the end cells when given (initial placement), otherwise
// an end cell reaches as far outward as inward.
std::vector<Real> voronoi(const std::vector<Real> &x, const Domain &d, bool bounded_ends) {
    const std::size_t n = x.size();
    std::vector<Real> dx(n);
    for (std::size_t j = 1; j + 1 < n; ++j) dx[j] = Real(0.5) * (x[j + 1] - x[j - 1]);
    if (d.periodic) {
        const Real L = d.length();
        dx[0] = Real(0.5) * (x[1] - (x[n - 1] - L));
        dx[n - 1] = Real(0.5) * ((x[0] + L) - x[n - 2]);
    } else if (bounded_ends) {
        dx[0] = Real(0.5) * (x[0] + x[1]) - d.xmin;
        dx[n - 1] = d.xmax - Real(0.5) * (x[n - 2] + x[n - 1]);
    } else {
        dx[0] = x[1] - x[0];
        dx[n - 1] = x[n - 1] - x[n - 2];
    }
    return dx;
}

} // namespace

CharacteristicSimulation::CharacteristicSimulation(const Settings &settings, VelocityField velocity,
                                                   ScalarField rho0)
    : m_settings(settings), m_velocity(std::move(velocity)), m_exact(m_velocity, rho0),
      m_rk(settings.scheme), m_n(settings.count) {
    const Domain &d = m_settings.domain;
    if (m_n < 2) throw InputError("characteristics: at least 2 particles are needed");
    if (!(d.xmax > d.xmin)) throw InputError("characteristics: domain.xmax must exceed xmin");
    if (!(m_settings.dt > 0)) throw InputError("characteristics: time.dt must be positive");

    const Real dx = d.length() / Real(m_n);
    m_x0.resize(m_n);
    m_rho0.resize(m_n);
    for (std::size_t j = 0; j < m_n; ++j) {
        m_x0[j] = d.xmin + (Real(j) + Real(0.5)) * dx;
        m_rho0[j] = rho0(m_x0[j]);
        if (!std::isfinite(m_rho0[j]))
            throw InputError(fmt::format("initial.rho is not finite at x = {}", m_x0[j]));
        const VelocitySample s = m_velocity(m_x0[j]);
        if (!std::isfinite(s.v) || !std::isfinite(s.dv))
            throw InputError(
                fmt::format("velocity.v or its derivative is not finite at x = {}", m_x0[j]));
    }
    m_dx0 = voronoi(m_x0, d, true);
    m_state.assign(3 * m_n, 0);
    std::copy(m_x0.begin(), m_x0.end(), m_state.begin());
}

void CharacteristicSimulation::rhs(const std::vector<Real> &y, std::vector<Real> &dydt) const {
    const std::size_t n = m_n;
    for (std::size_t j = 0; j < n; ++j) {
        const VelocitySample s = m_velocity(y[j]);
        dydt[j] = s.v;
        // Exact negatives of each other, so the RK update keeps log rho + log J to round-off.
        dydt[n + j] = -s.dv;
        dydt[2 * n + j] = s.dv;
    }
}

Real CharacteristicSimulation::step(Real t_stop) {
    const Real remaining = t_stop - m_time;
    if (!(remaining > 0)) return 0;
    // A step within a hair of t_stop lands on it, so that no step of round-off length follows.
    const bool land = remaining <= m_settings.dt * (1 + 1e-9);
    const Real h = land ? remaining : m_settings.dt;
    m_rk.step([this](Real, const std::vector<Real> &y, std::vector<Real> &d) { rhs(y, d); }, m_time,
              m_state, h);
    m_time = land ? t_stop : m_time + h;
    ++m_steps;
    check_finite();
    return h;
}

void CharacteristicSimulation::check_finite() const {
    static constexpr const char *names[3] = {"x", "log(rho/rho0)", "log J"};
    for (std::size_t b = 0; b < 3; ++b)
        for (std::size_t j = 0; j < m_n; ++j)
            if (!std::isfinite(m_state[b * m_n + j]))
                throw RunError(fmt::format(
                    "characteristics: particle {} (started at x = {}) has non-finite {} at t = {}; "
                    "is v finite along its path, or is time.dt too large?",
                    j + 1, m_x0[j], names[b], m_time));
}

bool CharacteristicSimulation::save_state(io::StateWriter &w) const {
    w.array("characteristics.state", m_state);
    w.value("characteristics.time", m_time);
    w.value("characteristics.steps", m_steps);
    return true;
}

void CharacteristicSimulation::load_state(io::StateReader &r) {
    r.array_into("characteristics.state", m_state, 3 * m_n);
    m_time = r.value<Real>("characteristics.time");
    m_steps = r.value<std::size_t>("characteristics.steps");
}

std::vector<Real> CharacteristicSimulation::positions() const {
    return {m_state.begin(), m_state.begin() + std::ptrdiff_t(m_n)};
}

std::vector<Real> CharacteristicSimulation::densities() const {
    std::vector<Real> rho(m_n);
    for (std::size_t j = 0; j < m_n; ++j) rho[j] = m_rho0[j] * std::exp(m_state[m_n + j]);
    return rho;
}

std::vector<Real> CharacteristicSimulation::jacobians() const {
    std::vector<Real> J(m_n);
    for (std::size_t j = 0; j < m_n; ++j) J[j] = std::exp(m_state[2 * m_n + j]);
    return J;
}

std::vector<Real> CharacteristicSimulation::masses() const {
    std::vector<Real> m(m_n);
    for (std::size_t j = 0; j < m_n; ++j)
        m[j] = m_rho0[j] * std::exp(m_state[m_n + j] + m_state[2 * m_n + j]) * m_dx0[j];
    return m;
}

std::vector<Real> CharacteristicSimulation::voronoi_lengths() const {
    return voronoi(positions(), m_settings.domain, false);
}

std::vector<Total> CharacteristicSimulation::totals() const {
    const std::vector<Real> m = masses();
    // Pairwise-free but ordered summation: the particle order is fixed, so the sum is
    // reproducible and its rounding is far below 1e-12 relative for any practical N.
    const Real mass = std::accumulate(m.begin(), m.end(), Real(0));

    const std::vector<Real> x = positions(), rho = densities();
    Real trap = 0;
    for (std::size_t j = 0; j + 1 < m_n; ++j)
        trap += Real(0.5) * (rho[j] + rho[j + 1]) * (x[j + 1] - x[j]);
    if (m_settings.domain.periodic)
        trap +=
            Real(0.5) * (rho[m_n - 1] + rho[0]) * (x[0] + m_settings.domain.length() - x[m_n - 1]);
    return {{"mass", mass}, {"mass_trapezoid", trap}};
}

std::vector<FieldError> CharacteristicSimulation::errors() const {
    const std::vector<Real> x = positions(), rho = densities(), dx = voronoi_lengths();
    ErrorNorms er("rho"), ex("x");
    for (std::size_t j = 0; j < m_n; ++j) {
        er.add(rho[j] - m_exact.density(x[j], m_time), dx[j]);
        ex.add(x[j] - m_exact.position(m_x0[j], m_time).x, dx[j]);
    }
    return {er.result(), ex.result()};
}

Snapshot CharacteristicSimulation::snapshot() const {
    const Domain &d = m_settings.domain;
    const std::vector<Real> x = positions(), rho = densities(), J = jacobians(), m = masses();

    // Output order: by wrapped position, so that files read left to right.
    std::vector<Real> xw(m_n);
    for (std::size_t j = 0; j < m_n; ++j) xw[j] = wrap(d, x[j]);
    std::vector<std::size_t> order(m_n);
    std::iota(order.begin(), order.end(), std::size_t(0));
    if (d.periodic)
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return xw[a] < xw[b]; });

    Snapshot s;
    s.time = m_time;
    s.dimension = 1;
    s.box_lo = {d.xmin, 0, 0};
    s.box_size = {d.length(), 0, 0};
    s.periodic = {d.periodic, false, false};
    std::vector<Real> masses, dens, jac; // masses rho J dx0
    for (std::size_t k = 0; k < m_n; ++k) {
        const std::size_t j = order[k];
        s.coordinates.push_back({xw[j], 0, 0});
        s.velocities.push_back({m_velocity(x[j]).v, 0, 0});
        s.ids.push_back(ParticleId(j + 1));
        masses.push_back(m[j]);
        dens.push_back(rho[j]);
        jac.push_back(J[j]);
    }
    s.add(fields::masses, std::move(masses));
    s.add(fields::densities, std::move(dens));
    s.add(fields::jacobians, std::move(jac));

    // The exact density over the domain; on an open domain also over wherever particles went.
    Real lo = d.xmin, hi = d.xmax;
    if (!d.periodic) {
        lo = std::min(lo, *std::min_element(x.begin(), x.end()));
        hi = std::max(hi, *std::max_element(x.begin(), x.end()));
    }
    Curve exact{"exact", Table({"x", "rho"})};
    for (std::size_t i = 0; i < curve_points; ++i) {
        const Real xi = lo + (hi - lo) * Real(i) / Real(curve_points - 1);
        exact.table.add_row({xi, m_exact.density(xi, m_time)});
    }
    s.curves.push_back(std::move(exact));
    // The writer names the method itself ("Scheme"); these add what distinguishes a run.
    s.scheme = {{"Integrator", std::string(integrators::name(m_settings.scheme))},
                {"TimeStep", fmt::format("{}", m_settings.dt)}};
    return s;
}

} // namespace particula::characteristics
