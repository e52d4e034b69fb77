// Checkpoints of the particle solver: every member that changes while it runs, as raw bytes.
#include <array>
#include <cstdint>
#include <queue>
#include <vector>

#include "particula/core/error.hpp"
#include "particula/methods/conservation_law/particle_solver.hpp"

namespace particula::conservation_law {

namespace {

/// The container under a priority queue, in its heap order (the standard keeps it as the
/// protected member `c`, which a derived class may name).
template <class Queue>
auto &heap_of(Queue &q) {
    struct Access : Queue {
        static auto &get(Queue &queue) { return queue.*(&Access::c); }
    };
    return Access::get(q);
}

} // namespace

void ParticleSolver::save_shocks(io::StateWriter &w) const {
    std::vector<ShockFixed> fixed;
    std::vector<Characteristic> absorbed;
    for (const ShockParticle &s : m_sp) {
        fixed.push_back(
            {s.left, s.right, s.w0, s.t0, s.rate, s.absorbed_left.size(), s.absorbed_right.size()});
        absorbed.insert(absorbed.end(), s.absorbed_left.begin(), s.absorbed_left.end());
        absorbed.insert(absorbed.end(), s.absorbed_right.begin(), s.absorbed_right.end());
    }
    w.array("cl.shock_particles", fixed);
    w.array("cl.shock_absorbed", absorbed);
}

void ParticleSolver::load_shocks(io::StateReader &r) {
    const auto fixed = r.array<ShockFixed>("cl.shock_particles");
    const auto absorbed = r.array<Characteristic>("cl.shock_absorbed");
    m_sp.clear();
    std::size_t k = 0;
    for (const ShockFixed &f : fixed) {
        if (k + f.absorbed_left + f.absorbed_right > absorbed.size())
            throw InputError("conservation_law: the checkpoint's shock particles are damaged");
        ShockParticle s{f.left, f.right, {}, {}, f.w0, f.t0, f.rate};
        const auto at = [&](std::size_t n) { return absorbed.begin() + std::ptrdiff_t(n); };
        s.absorbed_left.assign(at(k), at(k + f.absorbed_left));
        k += f.absorbed_left;
        s.absorbed_right.assign(at(k), at(k + f.absorbed_right));
        k += f.absorbed_right;
        m_sp.push_back(std::move(s));
    }
    if (k != absorbed.size())
        throw InputError("conservation_law: the checkpoint's shock particles are damaged");
}

void ParticleSolver::save_state(io::StateWriter &w) const {
    w.value("cl.time", m_t);
    w.array("cl.X", m_X);
    w.array("cl.u", m_u);
    w.array("cl.c", m_c);
    w.array("cl.next", m_next);
    w.array("cl.prev", m_prev);
    w.array("cl.version", m_version);
    w.array("cl.alive", m_alive);
    w.array("cl.shock", m_shock);
    w.array("cl.kind", m_kind);
    save_shocks(w);
    w.array("cl.shock_x", m_sx);
    w.array("cl.shock_x_time", m_sx_t);
    w.array("cl.shock_x_epoch", m_sx_epoch);
    w.value("cl.epoch", m_epoch);
    w.array("cl.id", m_id);
    w.array("cl.free", m_free);
    w.value("cl.head_tail_count", std::array<std::size_t, 3>{m_head, m_tail, m_count});
    w.value("cl.next_id", m_next_id);
    w.value("cl.balances", std::array<Real, 3>{m_removed_area, m_added_area, m_end_flux});
    w.value("cl.shape", std::array<bool, 2>{m_convex, m_has_inflection});
    w.value("cl.ustar", m_ustar);
    // The events field by field (an Event has padding, whose bytes are not its value).
    const auto &heap = heap_of(const_cast<decltype(m_queue) &>(m_queue));
    std::vector<Real> times;
    std::vector<int> kinds;
    std::vector<std::size_t> pairs;
    std::vector<std::uint64_t> versions;
    for (const Event &e : heap) {
        times.push_back(e.time);
        kinds.push_back(int(e.kind));
        pairs.insert(pairs.end(), {e.i, e.j});
        versions.insert(versions.end(), {e.vi, e.vj});
    }
    w.array("cl.queue_time", times);
    w.array("cl.queue_kind", kinds);
    w.array("cl.queue_pair", pairs);
    w.array("cl.queue_version", versions);
    w.value("cl.counters", m_counters);
}

void ParticleSolver::load_state(io::StateReader &r) {
    m_t = r.value<Real>("cl.time");
    r.array_into("cl.X", m_X);
    const std::size_t slots = m_X.size();
    r.array_into("cl.u", m_u, slots);
    r.array_into("cl.c", m_c, slots);
    r.array_into("cl.next", m_next, slots);
    r.array_into("cl.prev", m_prev, slots);
    r.array_into("cl.version", m_version, slots);
    r.array_into("cl.alive", m_alive, slots);
    r.array_into("cl.shock", m_shock, slots);
    r.array_into("cl.kind", m_kind);
    load_shocks(r);
    r.array_into("cl.shock_x", m_sx);
    r.array_into("cl.shock_x_time", m_sx_t);
    r.array_into("cl.shock_x_epoch", m_sx_epoch);
    m_epoch = r.value<std::uint64_t>("cl.epoch");
    r.array_into("cl.id", m_id, slots);
    r.array_into("cl.free", m_free);
    const auto ends = r.value<std::array<std::size_t, 3>>("cl.head_tail_count");
    m_head = ends[0];
    m_tail = ends[1];
    m_count = ends[2];
    m_next_id = r.value<ParticleId>("cl.next_id");
    const auto balances = r.value<std::array<Real, 3>>("cl.balances");
    const auto shape = r.value<std::array<bool, 2>>("cl.shape");
    m_removed_area = balances[0];
    m_added_area = balances[1];
    m_end_flux = balances[2];
    m_convex = shape[0];
    m_has_inflection = shape[1];
    m_ustar = r.value<Real>("cl.ustar");
    const auto times = r.array<Real>("cl.queue_time");
    const auto kinds = r.array<int>("cl.queue_kind");
    const auto pairs = r.array<std::size_t>("cl.queue_pair");
    const auto versions = r.array<std::uint64_t>("cl.queue_version");
    if (kinds.size() != times.size() || pairs.size() != 2 * times.size() ||
        versions.size() != 2 * times.size())
        throw InputError("conservation_law: the checkpoint's event queue is damaged");
    auto &heap = heap_of(m_queue);
    heap.clear();
    for (std::size_t k = 0; k < times.size(); ++k)
        heap.push_back({times[k], EventKind(kinds[k]), pairs[2 * k], pairs[2 * k + 1],
                        versions[2 * k], versions[2 * k + 1]});
    m_counters = r.value<SolverCounters>("cl.counters");
}

} // namespace particula::conservation_law
