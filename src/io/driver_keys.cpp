// The driver's keys, common to every case (run::prepare reads them).
#include "particula/io/keys.hpp"
#include "particula/io/units.hpp"

namespace particula::io {

const KeyTable &driver_keys() {
    // Runs of one dimension write CSV, of two or three VTK (only SPH has domain.dimension).
    auto dimension = [](const KeyValues &v) { return v.integer("domain.dimension", 1); };
    static const KeyTable table(
        "driver",
        {
            Key::choice("method", {}, std::nullopt)
                .doc("the method that runs the case (particula keys lists them)"),
            Key::string("description", "").doc("one line shown by particula list"),
            Key::real("time.end", std::nullopt, Bounds::positive())
                .doc("end time of the run")
                .example_value(Real(0.1)),
            Key::reals("output.times", std::nullopt)
                .default_by(
                    [](const KeyValues &v) -> std::optional<KeyValue> {
                        return std::vector<Real>{v.real("time.end")};
                    },
                    "[time.end]")
                .bounds_by(
                    [](const KeyValues &v) {
                        return Bounds{0, v.real("time.end"), true, false};
                    },
                    "in (0, time.end]")
                .doc("output times, increasing (time.end is always one); not with output.every"),
            Key::real("output.every", std::nullopt, Bounds::positive())
                .optional_key("the times of output.times")
                .example_value(Real(0.05))
                .doc("an output every this much time; not with output.times"),
            Key::boolean("output.initial", true).doc("write the initial state as output 0"),
            Key::string("output.checkpoint_every", "none")
                .doc("a checkpoint every this much simulated time (\"0.5\"), steps (\"100 "
                     "steps\") or wall-clock time (\"30 min\", \"90 s\", \"2 h\"); \"none\": "
                     "only at a signal, a failure and the end"),
            Key::integer("output.diagnostics_every", 0, Bounds::non_negative())
                .doc("a diagnostics row every this many steps (0: at outputs only)"),
            Key::boolean("output.csv", std::nullopt)
                .default_by([dimension](const KeyValues &v)
                                -> std::optional<KeyValue> { return dimension(v) == 1; },
                            "true in 1D, false in 2D and 3D")
                .doc("write snapshot_NNNN.csv"),
            Key::boolean("output.vtk", std::nullopt)
                .default_by([dimension](const KeyValues &v)
                                -> std::optional<KeyValue> { return dimension(v) > 1; },
                            "false in 1D, true in 2D and 3D")
                .doc("write snapshot_NNNN.vtu and snapshots.pvd"),
            Key::choice("units.length", length_unit_names(), "dimensionless")
                .doc("the unit of length of the case's numbers and outputs (all three units "
                     "dimensionless or none)"),
            Key::choice("units.mass", mass_unit_names(), "dimensionless").doc("the unit of mass"),
            Key::choice("units.time", time_unit_names(), "dimensionless").doc("the unit of time"),
        });
    return table;
}

} // namespace particula::io
