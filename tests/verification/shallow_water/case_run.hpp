#pragma once
// A built-in shallow-water case, built with overrides and one scheme, and run to a time: shared
// by the verification tests of both schemes.
#include <memory>
#include <string>
#include <vector>

#include "particula/core/simulation.hpp"
#include "particula/io/config.hpp"
#include "particula/methods/shallow_water/factory.hpp"

namespace particula::shallow_water::checks {

template <class Sim>
struct CaseRun {
    std::unique_ptr<Simulation> sim;
    Real t_end = 0;
    const Sim &typed() const { return dynamic_cast<const Sim &>(*sim); }
};

/// cases/<name>.toml with `overrides` and shallow_water.scheme = `scheme`.
template <class Sim>
CaseRun<Sim> make_case(const std::string &name, std::vector<std::string> overrides,
                       const std::string &scheme) {
    overrides.push_back("shallow_water.scheme=" + scheme);
    auto cfg = io::Config::from_file(std::string(PARTICULA_SOURCE_DIR) + "/cases/" + name + ".toml",
                                     overrides);
    CaseRun<Sim> r;
    r.t_end = cfg.real("time.end");
    r.sim = make_shallow_water(cfg);
    return r;
}

template <class Sim>
void advance(CaseRun<Sim> &r, Real t) {
    while (r.sim->time() < t) r.sim->step(t);
}

inline std::string count(std::size_t n) { return "particles.count=" + std::to_string(n); }

} // namespace particula::shallow_water::checks
