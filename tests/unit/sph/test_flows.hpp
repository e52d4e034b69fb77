#pragma once
// Initial data shared by the SPH engine's unit tests.
#include <array>
#include <random>

#include "particula/methods/sph/initial.hpp"

namespace sph_test {

using namespace particula;
using namespace particula::sph;

template <int D>
Box<D> unit_box(bool periodic = true) {
    std::array<bool, D> per{};
    per.fill(periodic);
    return Box<D>(Vec<D>::filled(0), Vec<D>::filled(1), per);
}

template <int D>
std::array<Boundary, D> all(Boundary b) {
    std::array<Boundary, D> a{};
    a.fill(b);
    return a;
}

/// A periodic box with the lattice jittered and random velocities: a generic flow.
template <int D>
InitialData<D> random_flow(std::size_t count, Lattice kind, unsigned seed) {
    Settings s;
    auto ic = uniform_box<D>(unit_box<D>(), all<D>(Boundary::periodic), count, kind, 1.0, 1.5, s);
    std::mt19937 gen(seed);
    std::uniform_real_distribution<Real> u(-1, 1);
    const Real dx = 1.0 / Real(count);
    for (std::size_t i = 0; i < ic.x.size(); ++i) {
        for (int a = 0; a < D; ++a) {
            ic.x[i][a] += 0.2 * dx * u(gen);
            ic.v[i][a] = 0.3 * u(gen);
        }
        ic.x[i] = ic.box.wrap(ic.x[i]);
        ic.e[i] *= 1 + 0.2 * u(gen);
    }
    return ic;
}

} // namespace sph_test
