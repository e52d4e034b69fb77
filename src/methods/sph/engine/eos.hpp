#pragma once
// Equations of state: ideal gas p = (gamma - 1) rho e, or isothermal p = c_s^2 rho.
#include <algorithm>
#include <cmath>

#include "particula/core/types.hpp"
#include "particula/methods/sph/settings.hpp"

namespace particula::sph::engine {

struct EquationOfState {
    Eos kind = Eos::ideal;
    Real gamma = 1.4;
    Real sound_speed = 1; ///< isothermal only

    explicit EquationOfState(const Settings &s)
        : kind(s.eos), gamma(s.gamma), sound_speed(s.sound_speed) {}

    /// Whether e is evolved (and conducted); for the isothermal EOS it is a placeholder.
    bool evolves_energy() const { return kind == Eos::ideal; }
    Real pressure(Real rho, Real e) const {
        if (kind == Eos::ideal) return (gamma - 1) * rho * e;
        return sound_speed * sound_speed * rho;
    }
    Real sound_speed_of(Real rho, Real p) const {
        if (kind == Eos::ideal) return std::sqrt(gamma * std::max(p, Real(0)) / rho);
        return sound_speed;
    }
};

} // namespace particula::sph::engine
