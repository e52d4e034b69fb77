// particula._particula: running a case (prepare, execute) and stepping a simulation.
#include <atomic>
#include <csignal>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <omp.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "particula/io/config.hpp"
#include "particula/io/hdf5_snapshot.hpp"
#include "particula/run/build_info.hpp"
#include "particula/run/registry.hpp"
#include "particula/run/resume.hpp"
#include "particula/run/runner.hpp"

namespace particula::python {

namespace {

run::PreparedRun prepare(const std::string &file, const std::vector<std::string> &overrides) {
    return run::prepare(io::Config::from_file(file, overrides));
}

// A signal handler can only talk through a global flag.
std::atomic<bool> g_stop{false};
extern "C" void on_sigint(int) { g_stop.store(true); }

/// Turns SIGINT into a clean stop of the run for the lifetime of the object (main thread
/// only: Python delivers signals there), restoring Python's handler afterwards.
class StopOnInterrupt {
public:
    StopOnInterrupt() {
        g_stop.store(false);
        const bool main_thread = py::module_::import("threading")
                                     .attr("current_thread")()
                                     .is(py::module_::import("threading").attr("main_thread")());
        if (main_thread) {
            m_previous = std::signal(SIGINT, on_sigint);
            m_installed = true;
        }
    }
    StopOnInterrupt(const StopOnInterrupt &) = delete;
    StopOnInterrupt &operator=(const StopOnInterrupt &) = delete;
    ~StopOnInterrupt() {
        if (m_installed) std::signal(SIGINT, m_previous);
    }

private:
    void (*m_previous)(int) = nullptr;
    bool m_installed = false;
};

/// Runs `prepared` into `output` (continuing the driver's state `resume` when given) and
/// returns its outputs, as run_case and resume_run give them.
py::dict execute(run::PreparedRun &prepared, const std::string &output, int threads, bool progress,
                 const run::DriverState *resume = nullptr) {
    if (threads > 0) omp_set_num_threads(threads);
    std::vector<Snapshot> snapshots;
    run::RunOptions options;
    options.output_dir = output;
    options.progress = progress;
    options.threads = threads;
    options.stop = &g_stop;
    options.resume = resume;
    options.on_snapshot = [&](std::size_t, const Snapshot &s) { snapshots.push_back(s); };
    run::RunSummary summary;
    {
        StopOnInterrupt guard;
        py::gil_scoped_release release;
        summary = run::execute(prepared, options);
    }
    py::list snaps, records;
    for (auto &s : snapshots) snaps.append(snapshot_dict(std::move(s)));
    for (const auto &o : summary.outputs) {
        py::dict r;
        r["index"] = o.index;
        r["time"] = o.time;
        r["step"] = o.step;
        r["totals"] = totals_dict(o.totals);
        r["errors"] = errors_dict(o.errors);
        records.append(r);
    }
    py::dict d;
    d["name"] = prepared.config.name();
    d["method"] = prepared.method;
    d["case_toml"] = prepared.config.resolved_toml();
    d["units"] = units_dict(prepared.units);
    d["snapshots"] = snaps;
    d["outputs"] = records;
    d["steps"] = summary.steps;
    d["wall_seconds"] = summary.wall_seconds;
    d["interrupted"] = summary.interrupted;
    return d;
}

py::dict run_case(const std::string &file, const std::vector<std::string> &overrides,
                  const std::string &output, int threads, bool progress) {
    run::PreparedRun prepared = prepare(file, overrides);
    if (!output.empty()) run::check_output_dir(output);
    return execute(prepared, output, threads, progress);
}

/// particula resume RUN_DIR: the run continued from its newest valid checkpoint; "notes" holds
/// the checkpoints passed over, "complete" whether nothing was left to run.
py::dict resume_run(const std::string &dir, const std::vector<std::string> &overrides, int threads,
                    bool progress) {
    run::ResumedRun resumed = run::prepare_resume(dir, overrides);
    py::dict d = execute(resumed.prepared, dir, threads, progress, &resumed.driver);
    d["checkpoint"] = resumed.checkpoint.string();
    d["notes"] = resumed.notes;
    d["complete"] = resumed.complete;
    return d;
}

/// A case prepared for stepping from Python.
class PySimulation {
public:
    PySimulation(const std::string &file, const std::vector<std::string> &overrides)
        : m_run(prepare(file, overrides)) {}

    Simulation &sim() { return *m_run.sim; }

    /// One step towards t_stop (time.end when not given); returns the time advanced.
    Real step(std::optional<Real> t_stop) {
        const Real stop = t_stop.value_or(m_run.t_end);
        if (!(stop > sim().time()))
            throw InputError(fmt::format("step: the simulation is at t = {:.17g}, not before {}",
                                         sim().time(),
                                         t_stop ? "t_stop" : "time.end (give step(t_stop))"));
        ++m_steps;
        return sim().step(stop);
    }

    /// Step until time t (hit exactly); Ctrl-C raises KeyboardInterrupt between steps.
    std::size_t advance_to(Real t) {
        std::size_t n = 0;
        while (sim().time() < t) {
            sim().step(t);
            ++n;
            ++m_steps;
            if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        }
        return n;
    }

    py::dict snapshot() {
        Snapshot s = sim().snapshot();
        s.step = m_steps;
        return snapshot_dict(std::move(s));
    }

    /// The state views as {HDF5 name: array} over the method's memory; `self` keeps it alive.
    static py::dict views(py::object self) {
        auto &me = self.cast<PySimulation &>();
        py::dict d;
        for (const StateView &v : me.sim().state_views()) {
            std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(v.rows)};
            const bool vector = v.field == &fields::coordinates || v.field == &fields::velocities;
            if (vector || v.cols > 1) shape.push_back(static_cast<py::ssize_t>(v.cols));
            py::array a(py::dtype::of<Real>(), shape, v.data, self);
            if (!v.writable) a.attr("setflags")(py::arg("write") = false);
            d[py::str(v.field->hdf5_name)] = a;
        }
        return d;
    }

    const run::PreparedRun &prepared() const { return m_run; }
    std::size_t steps() const { return m_steps; }

private:
    run::PreparedRun m_run;
    std::size_t m_steps = 0;
};

} // namespace

void bind_run(py::module_ &m) {
    m.def("field_dimensions", [] {
        py::dict d;
        for (const FieldDescriptor *f : fields::all)
            d[py::str(f->hdf5_name)] =
                py::make_tuple(f->units.mass, f->units.length, f->units.time);
        return d;
    });
    m.def("cases_dir", [] { return run::cases_dir().string(); });
    m.def("methods", [] {
        std::vector<std::pair<std::string, std::string>> out;
        for (const auto &e : run::methods()) out.emplace_back(e.name, e.summary);
        return out;
    });
    m.def(
        "resolve",
        [](const std::string &file, const std::vector<std::string> &overrides) {
            auto run = prepare(file, overrides);
            py::dict d;
            d["name"] = run.config.name();
            d["method"] = run.method;
            d["description"] = run.description;
            d["case_toml"] = run.config.resolved_toml();
            d["particles"] = run.sim->particle_count();
            d["dimension"] = run.sim->dimension();
            d["units"] = units_dict(run.units);
            return d;
        },
        "Validate a case file with overrides; the resolved configuration.");
    m.def("resume_run", &resume_run, py::arg("dir"), py::arg("overrides"), py::arg("threads"),
          py::arg("progress"));
    m.def("run_case", &run_case, py::arg("file"), py::arg("overrides"), py::arg("output"),
          py::arg("threads"), py::arg("progress"));
    m.def("read_snapshot",
          [](const std::string &file) { return snapshot_dict(io::read_snapshot_hdf5(file)); });
    py::class_<PySimulation>(m, "Simulation")
        .def(py::init<const std::string &, const std::vector<std::string> &>())
        .def("step", &PySimulation::step, py::arg("t_stop") = py::none(),
             "One step (or event) not past t_stop; returns the time advanced.")
        .def("advance_to", &PySimulation::advance_to, py::arg("t"))
        .def("snapshot", &PySimulation::snapshot)
        .def("views", &PySimulation::views)
        .def("errors", [](PySimulation &s) { return errors_dict(s.sim().errors()); })
        .def("totals", [](PySimulation &s) { return totals_dict(s.sim().totals()); })
        .def_property_readonly("time", [](PySimulation &s) { return s.sim().time(); })
        .def_property_readonly("steps", &PySimulation::steps)
        .def_property_readonly("dimension", [](PySimulation &s) { return s.sim().dimension(); })
        .def_property_readonly("particle_count",
                               [](PySimulation &s) { return s.sim().particle_count(); })
        .def_property_readonly("t_end", [](PySimulation &s) { return s.prepared().t_end; })
        .def_property_readonly("method", [](PySimulation &s) { return s.prepared().method; })
        .def_property_readonly("name", [](PySimulation &s) { return s.prepared().config.name(); })
        .def_property_readonly("units",
                               [](PySimulation &s) { return units_dict(s.prepared().units); });
}

} // namespace particula::python
