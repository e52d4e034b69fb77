#pragma once
// The conservative shallow-water run as the driver sees it (the same snapshot layout, totals and
// errors as ShallowWaterSimulation, with the particles at the centres of their segments).
#include <string>
#include <utility>
#include <vector>

#include "particula/core/simulation.hpp"
#include "particula/methods/shallow_water/conservative.hpp"
#include "particula/methods/shallow_water/simulation.hpp"

namespace particula::shallow_water {

class ConservativeSimulation : public SchemeSimulation<ConservativeSolver> {
public:
    ConservativeSimulation(ConservativeSolver solver, ExactSolution exact,
                           SchemeInfo scheme_info = {})
        : SchemeSimulation(std::move(solver), std::move(exact), std::move(scheme_info)) {}

    Snapshot snapshot() const override;
    /// "depth" and "u" at the segment centres, weighted by the segment lengths.
    std::vector<FieldError> errors() const override;
};

} // namespace particula::shallow_water
