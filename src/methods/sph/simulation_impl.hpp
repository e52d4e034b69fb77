#pragma once
// SphSimulation<D, K>: the Solver behind the Simulation interface, with snapshots, totals and
// errors against the exact solution.  Included by simulation_{1,2,3}d.cpp only (and, over the
// distributed solver's gathered state, by distributed/simulation.hpp).
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "distributed/factory.hpp"
#include "engine/solver.hpp"
#include "particula/core/error.hpp"
#include "particula/core/error_norms.hpp"
#include "particula/kernels/kernels.hpp"
#include "particula/methods/sph/interpolant.hpp"
#include "particula/methods/sph/keys.hpp"
#include "particula/methods/sph/simulation.hpp"
#include "particula/neighbours/cell_list.hpp"
#include "particula/parallel/mpi.hpp"

namespace particula::sph {

template <int D, class K, class Engine = Solver<D, K, neighbours::CellList<D>>>
class SphSimulation : public Simulation {
public:
    SphSimulation(InitialData<D> initial, const Settings &settings, ExactSolution exact)
        : m_solver(std::move(initial), settings), m_exact(std::move(exact)) {}

    int dimension() const override { return D; }
    Real time() const override { return m_solver.time(); }
    std::size_t particle_count() const override { return m_solver.size(); }
    Real step(Real t_stop) override { return m_solver.step(t_stop); }

    Snapshot snapshot() const override {
        Snapshot s;
        const auto &box = m_solver.box();
        s.time = time();
        s.dimension = D;
        for (int a = 0; a < D; ++a) {
            s.box_lo[std::size_t(a)] = box.lo[a];
            s.box_size[std::size_t(a)] = box.length(a);
            s.periodic[std::size_t(a)] = box.periodic[std::size_t(a)];
        }
        const std::size_t n = m_solver.size();
        const auto x = m_solver.x();
        const auto v = m_solver.v();
        s.coordinates.resize(n);
        s.velocities.resize(n);
        s.ids.assign(m_solver.ids().begin(), m_solver.ids().end());
        for (std::size_t i = 0; i < n; ++i) {
            s.coordinates[i] = pad3(x[i]);
            s.velocities[i] = pad3(v[i]);
        }
        auto col = [&](const FieldDescriptor &field, std::span<const Real> f) {
            s.add(field, std::vector<Real>(f.begin(), f.end()));
        };
        col(fields::masses, m_solver.m());
        col(fields::densities, m_solver.rho()); // by kernel summation
        col(fields::internal_energies, m_solver.e());
        col(fields::pressures, m_solver.p());
        col(fields::smoothing_lengths, m_solver.h()); // h = eta (m/rho)^(1/D)
        col(fields::viscosity_parameters, m_solver.alpha());
        col(fields::diffusion_parameters, m_solver.alpha_u());
        if (m_exact.at) s.curves.push_back({"exact", exact_curve()});
        if constexpr (D == 1) s.curves.push_back({"interpolant", interpolant_curve()});
        const auto &set = m_solver.settings();
        s.scheme = {{"Formulation", to_string(set.scheme)},
                    {"Density", density_names().name(set.density)},
                    {"SmoothingLength", smoothing_length_names().name(set.smoothing)},
                    {"EnergyEquation", energy_form_names().name(energy_form(set))},
                    {"Kernel", K::name},
                    {"Eta", fmt::format("{}", set.eta)},
                    {"Gamma", fmt::format("{}", set.gamma)},
                    {"EOS", set.eos == Eos::ideal ? "ideal" : "isothermal"},
                    {"ViscosityAlpha", fmt::format("{}", set.alpha)},
                    {"ViscositySwitch", to_string(set.viscosity_switch)},
                    {"Balsara", set.balsara ? "yes" : "no"},
                    {"ConductivityAlpha", fmt::format("{}", set.alpha_u)},
                    {"ConductivitySwitch", set.conductivity_switch ? "price_2008" : "none"}};
        return s;
    }

    std::vector<Total> totals() const override {
        std::vector<Total> t;
        t.emplace_back("mass", m_solver.total_mass());
        const auto p = m_solver.total_momentum();
        const char *names[3] = {"momentum_x", "momentum_y", "momentum_z"};
        for (int a = 0; a < D; ++a) t.emplace_back(names[a], p[a]);
        const Real ek = m_solver.kinetic_energy(), eu = m_solver.thermal_energy();
        t.emplace_back("energy", ek + eu);
        t.emplace_back("kinetic_energy", ek);
        t.emplace_back("thermal_energy", eu);
        // Individual steps: the particles on each time-step bin (step = block / 2^k).
        const auto bins = m_solver.bin_counts();
        for (std::size_t k = 0; k < bins.size(); ++k)
            t.emplace_back(fmt::format("time_bin_{}", k), Real(bins[k]));
        return t;
    }

    /// L1 = mean over particles of |f_i - f_exact(x_i)| (PySPH's convention: ErrorNorms with
    /// weights 1/N), L2 the root mean square, Linf the maximum; x_i is the x coordinate (tubes)
    /// or the distance to the centre.
    std::vector<FieldError> errors() const override {
        if (!m_exact.at) return {};
        const std::size_t n = m_solver.size();
        const auto x = m_solver.x();
        const auto v = m_solver.v();
        const auto rho = m_solver.rho();
        const auto p = m_solver.p();
        const auto e = m_solver.e();
        std::vector<ErrorNorms> norms{ErrorNorms("rho"), ErrorNorms(velocity_name())};
        if (m_exact.has_energy) {
            norms.emplace_back("p");
            norms.emplace_back("e");
        }
        const Real weight = 1 / Real(n);
        for (std::size_t i = 0; i < n; ++i) {
            Real coord = 0, vel = 0;
            local_coordinates(x[i], v[i], coord, vel);
            const ExactState ex = m_exact.at(coord, time());
            const Real diff[4] = {rho[i] - ex.rho, vel - ex.v, p[i] - ex.p, e[i] - ex.e};
            for (std::size_t k = 0; k < norms.size(); ++k) norms[k].add(diff[k], weight);
        }
        std::vector<FieldError> out;
        for (const auto &f : norms) out.push_back(f.result());
        return out;
    }

    /// Velocities writable (the next step starts from them); the rest read-only, as changing
    /// positions, masses or energies would leave the densities and forces of the last step
    /// inconsistent.
    std::vector<StateView> state_views() override {
        static_assert(sizeof(Vec<D>) == D * sizeof(Real), "Vec<D> is D contiguous reals");
        const std::size_t n = m_solver.size();
        auto view = [n](const FieldDescriptor &f, const void *data, std::size_t cols,
                        bool writable) {
            return StateView{&f, static_cast<Real *>(const_cast<void *>(data)), n, cols, writable};
        };
        return {view(fields::coordinates, m_solver.x().data(), D, false),
                view(fields::velocities, m_solver.velocities().data(), D, true),
                view(fields::masses, m_solver.m().data(), 1, false),
                view(fields::densities, m_solver.rho().data(), 1, false),
                view(fields::internal_energies, m_solver.e().data(), 1, false),
                view(fields::pressures, m_solver.p().data(), 1, false),
                view(fields::smoothing_lengths, m_solver.h().data(), 1, false)};
    }

    bool save_state(io::StateWriter &w) const override {
        if constexpr (requires { m_solver.save_state(w); }) {
            m_solver.save_state(w);
            return true;
        } else {
            return false; // an engine without checkpoints
        }
    }
    void load_state(io::StateReader &r) override {
        if constexpr (requires { m_solver.load_state(r); })
            m_solver.load_state(r);
        else
            Simulation::load_state(r);
    }

    const Engine &solver() const { return m_solver; }

private:
    void local_coordinates(const Vec<D> &x, const Vec<D> &v, Real &coord, Real &vel) const {
        if (m_exact.geometry == ExactSolution::Geometry::along_x) {
            coord = x[0];
            vel = v[0];
            return;
        }
        Vec<D> c;
        for (int a = 0; a < D; ++a) c[a] = m_exact.centre[std::size_t(a)];
        const Vec<D> d = m_solver.box().separation(x, c);
        coord = norm(d);
        if (m_exact.velocity == ExactSolution::Velocity::azimuthal) {
            if constexpr (D == 2)
                vel = coord > 0 ? (d[0] * v[1] - d[1] * v[0]) / coord : 0;
            else
                vel = 0;
        } else {
            vel = coord > 0 ? dot(d, v) / coord : 0;
        }
    }

    /// The name of the velocity the exact solution gives: "vx" along a tube, "v" radial,
    /// "vphi" azimuthal.
    const char *velocity_name() const {
        switch (m_exact.velocity) {
        case ExactSolution::Velocity::x:
            return "vx";
        case ExactSolution::Velocity::radial:
            return "v";
        default:
            return "vphi";
        }
    }

    Table exact_curve() const {
        const bool radial = m_exact.geometry == ExactSolution::Geometry::radial;
        // The velocity column is named as in errors(): the azimuthal one is "vphi".  Without an
        // exact energy (the Gresho vortex) there is no "e" column rather than zeros.
        std::vector<std::string> names{radial ? "r" : "x", "rho", velocity_name(), "p"};
        if (m_exact.has_energy) names.emplace_back("e");
        Table t(names);
        const int samples = 2001;
        for (int k = 0; k < samples; ++k) {
            const Real c = m_exact.lo + (m_exact.hi - m_exact.lo) * Real(k) / Real(samples - 1);
            const ExactState s = m_exact.at(c, time());
            std::vector<Real> row{c, s.rho, s.v, s.p};
            if (m_exact.has_energy) row.push_back(s.e);
            t.add_row(row);
        }
        return t;
    }

    /// The normalised (Shepard) SPH interpolant of rho, v, p and e at 4 points per particle
    /// along the tube: near a wall the plain sum would miss the mirror particles' share.
    Table interpolant_curve() const {
        const auto &box = m_solver.box();
        const std::size_t n = m_solver.size();
        const std::size_t samples = 4 * n + 1;
        std::vector<Vec<D>> pts(samples);
        for (std::size_t k = 0; k < samples; ++k)
            pts[k][0] = box.lo[0] + box.length(0) * Real(k) / Real(samples - 1);
        const ParticleCloud<D> cloud{box, m_solver.x(), m_solver.m(), m_solver.rho(), m_solver.h()};
        const auto kernel = kernels::kernel_from_name(K::name);
        std::vector<Real> vx(n);
        for (std::size_t i = 0; i < n; ++i) vx[i] = m_solver.v()[i][0];
        const std::span<const Real> fields[4] = {m_solver.rho(), vx, m_solver.p(), m_solver.e()};
        Table t({"x", "rho", "vx", "p", "e"});
        t.columns[0].resize(samples);
        for (std::size_t k = 0; k < samples; ++k) t.columns[0][k] = pts[k][0];
        for (std::size_t c = 0; c < 4; ++c)
            t.columns[c + 1] =
                interpolate<D>(kernel, cloud, fields[c], pts, InterpolantForm::shepard).value;
        return t;
    }

    Engine m_solver;
    ExactSolution m_exact;
};

template <int D>
std::unique_ptr<Simulation> make_simulation(InitialData<D> initial, const Settings &settings,
                                            kernels::KernelKind kernel, ExactSolution exact) {
#ifdef PARTICULA_HAS_MPI
    if (parallel::active()) {
        if (settings.time_steps == TimeSteps::individual)
            throw InputError("sph.time_steps = \"individual\" is not available in a run across "
                             "processes (mpirun) yet: use --set sph.time_steps=global");
        return make_distributed_simulation<D>(std::move(initial), settings, kernel,
                                              std::move(exact));
    }
#endif
    return kernels::with_kernel<D>(kernel, [&](auto k) -> std::unique_ptr<Simulation> {
        using Kern = decltype(k);
        return std::make_unique<SphSimulation<D, Kern>>(std::move(initial), settings,
                                                        std::move(exact));
    });
}

} // namespace particula::sph
