#pragma once
// The distributed solver seen as one process sees its solver: the whole state gathered on
// rank 0 in identifier order (collective; other ranks hold nothing), with the accessors and
// totals the SPH simulation reads.  Totals are summed in identifier order, so that they do
// not depend on the ranks either.
#include <cstddef>
#include <initializer_list>
#include <span>
#include <vector>

#include <mpi.h>

#include "distributed/comm.hpp"
#include "distributed/solver.hpp"
#include "particula/io/state.hpp"

namespace particula::sph::distributed {

template <int D, class K>
class Gathered {
public:
    Gathered(InitialData<D> init, const Settings &settings) : m_solver(std::move(init), settings) {}

    Real step(Real t_stop) { return m_solver.step(t_stop); }
    Real time() const { return m_solver.time(); }
    const Box<D> &box() const { return m_solver.box(); }
    const Settings &settings() const { return m_solver.settings(); }
    const Solver<D, K> &distributed() const { return m_solver; }
    /// Every particle on rank 0, none elsewhere.
    std::size_t size() const { return world_rank() == 0 ? m_solver.global_size() : 0; }

    /// Gathers the state of the last step on rank 0 (collective; once per step).
    void gather() const;

    /// This rank's part of the run (not gathered): each rank saves and loads its own.
    void save_state(io::StateWriter &w) const { m_solver.save_state(w); }
    void load_state(io::StateReader &r) {
        m_solver.load_state(r);
        m_gathered_step = -1;
    }

    std::span<const Vec<D>> x() const { return m_x; }
    std::span<const Vec<D>> v() const { return m_v; }
    std::span<Vec<D>> velocities() { return m_v; }
    std::span<const ParticleId> ids() const { return m_id; }
    std::span<const Real> m() const { return m_col[0]; }
    std::span<const Real> rho() const { return m_col[1]; }
    std::span<const Real> e() const { return m_col[2]; }
    std::span<const Real> p() const { return m_col[3]; }
    std::span<const Real> h() const { return m_col[4]; }
    std::span<const Real> alpha() const { return m_col[5]; }
    std::span<const Real> alpha_u() const { return m_col[6]; }

    /// Distributed runs step every particle together: no time-step bins to report.
    std::vector<std::size_t> bin_counts() const { return {}; }

    Real total_mass() const {
        Real s = 0;
        for (Real mi : m_col[0]) s += mi;
        return s;
    }
    Vec<D> total_momentum() const {
        Vec<D> s{};
        for (std::size_t i = 0; i < m_x.size(); ++i) s += m_col[0][i] * m_v[i];
        return s;
    }
    Real kinetic_energy() const {
        Real s = 0;
        for (std::size_t i = 0; i < m_x.size(); ++i) s += Real(0.5) * m_col[0][i] * norm2(m_v[i]);
        return s;
    }
    Real thermal_energy() const {
        Real s = 0;
        for (std::size_t i = 0; i < m_x.size(); ++i) s += m_col[0][i] * m_col[2][i];
        return s;
    }

private:
    static constexpr std::size_t scalars = 7; ///< m, rho, e, p, h, alpha, alpha_u
    static constexpr std::size_t per_particle = 2 * D + scalars; ///< x, v and the scalars

    Solver<D, K> m_solver;
    mutable long m_gathered_step = -1;
    mutable std::vector<Vec<D>> m_x, m_v;
    mutable std::vector<ParticleId> m_id;
    mutable std::vector<Real> m_col[scalars];
};

template <int D, class K>
void Gathered<D, K>::gather() const {
    if (m_gathered_step == m_solver.steps()) return;
    m_gathered_step = m_solver.steps();
    const auto &p = m_solver.particles();
    const std::size_t n = m_solver.local_size();
    std::vector<Real> mine;
    mine.reserve(n * per_particle);
    std::vector<ParticleId> my_ids(n);
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = m_solver.own_slot(k);
        my_ids[k] = p.id[i];
        for (int a = 0; a < D; ++a) mine.push_back(p.x[i][a]);
        for (int a = 0; a < D; ++a) mine.push_back(p.v[i][a]);
        for (Real f : {p.m[i], p.rho[i], p.e[i], p.p[i], p.h[i], p.alpha[i], p.alpha_u[i]})
            mine.push_back(f);
    }
    const int ranks = world_size(), root = world_rank() == 0;
    std::vector<int> counts(static_cast<std::size_t>(ranks), 0),
        displs(static_cast<std::size_t>(ranks), 0);
    const int count = int(n);
    MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    for (std::size_t r = 1; r < counts.size(); ++r) displs[r] = displs[r - 1] + counts[r - 1];
    const std::size_t total = root ? std::size_t(displs.back() + counts.back()) : 0;
    std::vector<ParticleId> ids(total);
    MPI_Gatherv(my_ids.data(), count, MPI_UINT64_T, ids.data(), counts.data(), displs.data(),
                MPI_UINT64_T, 0, MPI_COMM_WORLD);
    for (std::size_t r = 0; r < counts.size(); ++r) {
        counts[r] *= int(per_particle);
        displs[r] *= int(per_particle);
    }
    std::vector<Real> all(total * per_particle);
    MPI_Gatherv(mine.data(), int(mine.size()), MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                MPI_DOUBLE, 0, MPI_COMM_WORLD);
    // Identifiers are 1..N: particle k goes to entry id - 1.
    m_x.assign(total, Vec<D>{});
    m_v.assign(total, Vec<D>{});
    m_id.resize(total);
    for (auto &c : m_col) c.assign(total, 0);
    for (std::size_t k = 0; k < total; ++k) {
        const std::size_t i = std::size_t(ids[k] - 1);
        const Real *f = all.data() + k * per_particle;
        m_id[i] = ids[k];
        for (int a = 0; a < D; ++a) {
            m_x[i][a] = f[a];
            m_v[i][a] = f[D + a];
        }
        for (std::size_t c = 0; c < scalars; ++c) m_col[c][i] = f[2 * D + c];
    }
}

} // namespace particula::sph::distributed
