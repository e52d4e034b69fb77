// Setting up the particle method: the checks of the settings and the initial data, the flux's
// curvature on the data range with inflection particles where it changes sign, and the chain
// with its first events.  The rest of ParticleSolver lives in particle_solver_*.cpp.
#include "particula/methods/conservation_law/particle_solver.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "particula/core/error.hpp"

namespace particula::conservation_law {

namespace {

void check_settings(const SolverSettings &s) {
    if (!(s.hi > s.lo) || !std::isfinite(s.lo) || !std::isfinite(s.hi))
        throw InputError("conservation law: the domain needs lo < hi, both finite");
    if (!(s.d_max > 0) || !std::isfinite(s.d_max))
        throw InputError("conservation law: d_max must be finite and > 0");
    if ((s.left == Boundary::periodic) != (s.right == Boundary::periodic))
        throw InputError("conservation law: a periodic boundary must be periodic on both sides");
}

/// The checked initial particles, of which only the outer two of any run at one position are
/// kept (the left and right limits of a jump).
void initial_data(const SolverSettings &s, const std::vector<Real> &x, const std::vector<Real> &u,
                  std::vector<Real> &xs, std::vector<Real> &us) {
    const bool periodic = s.left == Boundary::periodic;
    if (x.size() != u.size()) throw InputError("conservation law: x and u differ in length");
    for (std::size_t k = 0; k < x.size(); ++k) {
        if (!std::isfinite(x[k]) || !std::isfinite(u[k]))
            throw InputError(fmt::format("conservation law: initial particle {} is not finite "
                                         "(x = {}, u = {})",
                                         k, x[k], u[k]));
        if (k > 0 && x[k] < x[k - 1])
            throw InputError("conservation law: initial particles must be sorted by x");
        if (x[k] < s.lo || x[k] > s.hi || (periodic && x[k] >= s.hi))
            throw InputError(fmt::format("conservation law: initial particle at x = {} lies "
                                         "outside the domain [{}, {}]",
                                         x[k], s.lo, s.hi));
        const bool mid = xs.size() >= 2 && xs[xs.size() - 1] == x[k] && xs[xs.size() - 2] == x[k];
        if (mid) {
            us.back() = u[k];
            continue;
        }
        xs.push_back(x[k]);
        us.push_back(u[k]);
    }
    if (xs.size() < (periodic ? 4u : 2u))
        throw InputError("conservation law: too few particles (at least 4 periodic, 2 bounded)");
}

/// The range of the data and of the inflow values.
std::pair<Real, Real> data_range(const SolverSettings &s, const std::vector<Real> &us) {
    Real umin = *std::min_element(us.begin(), us.end());
    Real umax = *std::max_element(us.begin(), us.end());
    if (s.left == Boundary::inflow) {
        umin = std::min(umin, s.left_value);
        umax = std::max(umax, s.left_value);
    }
    if (s.right == Boundary::inflow) {
        umin = std::min(umin, s.right_value);
        umax = std::max(umax, s.right_value);
    }
    return {umin, umax};
}

/// The inflection point u* of the flux on the data range, checked against what inflection
/// particles support.
Real inflection_point(const SolverSettings &s, Real umin, Real umax) {
    const std::vector<Real> infl = s.flux.inflections(umin, umax);
    if (infl.size() != 1)
        throw InputError(fmt::format(
            "conservation law: flux '{}' has {} inflection points on the data range [{}, "
            "{}]; the particle method handles one (inflection particles, Sect. 6 of "
            "Farjoun-Seibold); narrow the data range",
            s.flux.name(), infl.size(), umin, umax));
    const Real ustar = infl.front();
    if (!(s.flux.d3f(ustar) < 0))
        throw InputError(fmt::format(
            "conservation law: flux '{}' has an inflection point at u = {} where f' has a "
            "minimum (f''' >= 0); inflection particles are implemented for a maximum of f' "
            "(f''' < 0, as Buckley-Leverett)",
            s.flux.name(), ustar));
    if (s.source)
        throw InputError("conservation law: inflection particles are implemented without "
                         "source terms");
    return ustar;
}

/// The Lax-Oleinik envelope needs one curvature; across an inflection point it still picks the
/// equal-area jump of every fold when all jumps go one way, as they do for monotone data (the
/// lower envelope for decreasing data, the upper one for increasing data).
void check_envelope_data(const SolverSettings &s, const std::vector<Real> &us) {
    std::vector<Real> v;
    if (s.left == Boundary::inflow) v.push_back(s.left_value);
    v.insert(v.end(), us.begin(), us.end());
    if (s.right == Boundary::inflow) v.push_back(s.right_value);
    const bool down = std::is_sorted(v.rbegin(), v.rend());
    const bool up = std::is_sorted(v.begin(), v.end());
    if ((down || up) && s.left != Boundary::periodic) return;
    throw InputError(fmt::format(
        "conservation law: shocks = \"envelope\" with flux '{}' and data on both sides of its "
        "inflection point needs monotone data on a bounded domain (the Lax-Oleinik envelope "
        "holds for a convex or concave flux); use shocks = \"shock_particles\" or \"merge\"",
        s.flux.name()));
}

void check_source(const SolverSettings &s) {
    if (!(s.dt > 0) || !std::isfinite(s.dt))
        throw InputError("conservation law: a source term needs a time step dt > 0");
    if (!(s.d_min >= 0) || !(s.d_min < s.d_max))
        throw InputError("conservation law: with a source, 0 <= d_min < d_max");
    if (s.shocks != ShockTreatment::merge)
        throw InputError("conservation law: a source term needs shocks = \"merge\"");
}

} // namespace

ParticleSolver::ParticleSolver(SolverSettings settings, const std::vector<Real> &x,
                               const std::vector<Real> &u)
    : m_settings(std::move(settings)) {
    const SolverSettings &s = m_settings;
    check_settings(s);
    std::vector<Real> xs, us;
    initial_data(s, x, u, xs, us);
    const auto [umin, umax] = data_range(s, us);
    flux::Curvature c = s.flux.curvature(umin, umax);
    if (c == flux::Curvature::mixed) c = add_inflection_particles(xs, us, umin, umax);
    if (c == flux::Curvature::kink) {
        const auto piece = s.flux.kink(umin, umax);
        throw InputError(fmt::format(
            "conservation law: flux '{}' has a kink (f' jumps) between u = {} and {}: the "
            "particle method needs a flux that is convex or concave between inflection points, "
            "with f' continuous",
            s.flux.name(), (*piece)[0], (*piece)[1]));
    }
    if (c == flux::Curvature::linear)
        throw InputError(fmt::format("conservation law: flux '{}' is linear on [{}, {}]",
                                     s.flux.name(), umin, umax));
    m_convex = c == flux::Curvature::convex;
    // Across an inflection point the envelope's side follows the direction of the (monotone)
    // data instead: its jumps all go down (lower envelope) or all up (upper).
    if (m_has_inflection && s.shocks == ShockTreatment::envelope)
        m_convex = std::is_sorted(us.rbegin(), us.rend());
    if (s.source) check_source(s);
    link(xs, us);
    for (const std::size_t i : chain_order()) schedule_pair(i);
    schedule_inflow();
}

flux::Curvature ParticleSolver::add_inflection_particles(std::vector<Real> &xs,
                                                         std::vector<Real> &us, Real umin,
                                                         Real umax) {
    const SolverSettings &s = m_settings;
    m_ustar = inflection_point(s, umin, umax);
    auto opposite = [this](Real v, Real w) { return (v - m_ustar) * (w - m_ustar) < 0; };
    if ((s.left == Boundary::inflow && opposite(s.left_value, us.front())) ||
        (s.right == Boundary::inflow && opposite(s.right_value, us.back())))
        throw InputError("conservation law: an inflow value and the data next to it lie on "
                         "different sides of the inflection point of the flux");
    m_has_inflection = true;
    if (s.shocks == ShockTreatment::envelope) check_envelope_data(s, us);
    // Sect. 6: a particle at u* between any two neighbours on different sides of u*, at the
    // crossing of the piecewise linear data (at the jump itself for a jump).
    std::vector<Real> xi, ui;
    auto side = [this](Real v) { return v > m_ustar ? 1 : (v < m_ustar ? -1 : 0); };
    const std::size_t n = xs.size();
    for (std::size_t k = 0; k < n; ++k) {
        xi.push_back(xs[k]);
        ui.push_back(us[k]);
        const bool last = k + 1 == n;
        if (last && !periodic()) break;
        const Real x2 = last ? xs[0] + period() : xs[k + 1];
        const Real u2 = last ? us[0] : us[k + 1];
        if (side(us[k]) * side(u2) < 0) {
            const Real w = (m_ustar - us[k]) / (u2 - us[k]);
            const Real xc = xs[k] + w * (x2 - xs[k]);
            if (last && xc >= s.hi) {
                xi.insert(xi.begin(), xc - period());
                ui.insert(ui.begin(), m_ustar);
            } else {
                xi.push_back(xc);
                ui.push_back(m_ustar);
            }
        }
    }
    xs = std::move(xi);
    us = std::move(ui);
    return s.flux.d2f(umin) > 0 ? flux::Curvature::convex : flux::Curvature::concave;
}

void ParticleSolver::link(const std::vector<Real> &xs, const std::vector<Real> &us) {
    std::size_t prev = none;
    for (std::size_t k = 0; k < xs.size(); ++k) {
        const std::size_t i = new_slot();
        set_state(i, xs[k], us[k]);
        m_prev[i] = prev;
        if (prev != none)
            m_next[prev] = i;
        else
            m_head = i;
        prev = i;
    }
    m_tail = prev;
    if (periodic()) {
        m_next[m_tail] = m_head;
        m_prev[m_head] = m_tail;
    }
}

} // namespace particula::conservation_law
