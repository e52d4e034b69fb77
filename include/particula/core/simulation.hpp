#pragma once
// The one runtime interface between a method and the driver: one virtual call per step.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "particula/core/error.hpp"
#include "particula/core/fields.hpp"
#include "particula/core/snapshot.hpp"
#include "particula/core/types.hpp"

namespace particula {

namespace io {
class StateWriter;
class StateReader;
} // namespace io

/// Error norms of one field against its exact solution at the current time.  Each method
/// documents its norm (for particle methods: sums weighted by the particle's share of the
/// domain, so that L1 approximates the integral norm).
struct FieldError {
    std::string field;
    Real l1 = 0;
    Real l2 = 0;
    Real linf = 0;
};

/// A per-particle array of a method's own state, seen in place: `rows` particles of `cols`
/// values each, row-major, at `data`.  Valid until the next step (a step may reorder or
/// reallocate the particles).  A `writable` view may be changed between steps, and the next
/// step starts from the changed values.
struct StateView {
    const FieldDescriptor *field = nullptr;
    Real *data = nullptr;
    std::size_t rows = 0;
    std::size_t cols = 1;
    bool writable = false;
};

/// A conserved or monitored total, e.g. {"mass", 6.28}.
using Total = std::pair<std::string, Real>;

class Simulation {
public:
    virtual ~Simulation() = default;

    virtual int dimension() const = 0;
    virtual Real time() const = 0;
    virtual std::size_t particle_count() const = 0;

    /// Advance by one step (or one event) without passing t_stop; returns the time advanced.
    /// A non-finite value throws RunError naming the particle, field and time.
    virtual Real step(Real t_stop) = 0;

    /// The state at the current time, for output.
    virtual Snapshot snapshot() const = 0;

    /// Totals for diagnostics.csv: mass, momentum, energy where defined.
    virtual std::vector<Total> totals() const = 0;

    /// Errors against the exact solution at the current time; empty where none is known.
    virtual std::vector<FieldError> errors() const { return {}; }

    /// The particles' state in place (for programs that change it between steps, such as the
    /// Python module); empty where a method offers no views (snapshot() is then the copy).
    virtual std::vector<StateView> state_views() { return {}; }

    /// Checkpoints: writes everything that determines the method's future, bit for bit (the
    /// parts that follow from the case, such as fluxes and settings, are rebuilt from it);
    /// false where the method writes no checkpoints.
    virtual bool save_state(io::StateWriter &) const { return false; }
    /// Restores a state written by save_state into a simulation built from the same case, so
    /// that the following steps are those the saved simulation would have taken.
    virtual void load_state(io::StateReader &) {
        throw InputError("this method cannot continue from a checkpoint");
    }
};

} // namespace particula
