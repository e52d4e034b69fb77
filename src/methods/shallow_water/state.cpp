// Checkpoints of the shallow-water solvers: every member that changes while they run, as raw
// bytes (the work arrays of one evaluation are rebuilt by the next).
#include <array>
#include <span>
#include <utility>

#include "particula/core/error.hpp"
#include "particula/methods/shallow_water/conservative.hpp"
#include "particula/methods/shallow_water/conservative_2d.hpp"
#include "particula/methods/shallow_water/solver.hpp"

namespace particula::shallow_water {

void Solver::save_state(io::StateWriter &w) const {
    w.array("sw.x", m_x);
    w.array("sw.h", m_h);
    w.array("sw.u", m_u);
    w.array("sw.m", m_m);
    w.array("sw.id", m_id);
    w.value("sw.next_id", m_next_id);
    w.value("sw.time", m_t);
    w.value("sw.outflow", m_outflow);
    const std::array<std::size_t, 3> counts{m_steps, m_inserted, m_merged};
    w.value("sw.counts", counts);
}

void Solver::load_state(io::StateReader &r) {
    r.array_into("sw.x", m_x);
    const std::size_t n = m_x.size();
    r.array_into("sw.h", m_h, n);
    r.array_into("sw.u", m_u, n);
    r.array_into("sw.m", m_m, n);
    r.array_into("sw.id", m_id, n);
    m_next_id = r.value<ParticleId>("sw.next_id");
    m_t = r.value<Real>("sw.time");
    m_outflow = r.value<Real>("sw.outflow");
    const auto counts = r.value<std::array<std::size_t, 3>>("sw.counts");
    m_steps = counts[0];
    m_inserted = counts[1];
    m_merged = counts[2];
}

void ConservativeSolver::save_state(io::StateWriter &w) const {
    w.array("swc.X", m_X);
    w.array("swc.V", m_V);
    w.array("swc.u", m_u);
    w.array("swc.id", m_id);
    w.value("swc.next_id", m_next_id);
    w.value("swc.ends", std::array<End, 2>{m_left, m_right});
    w.value("swc.time", m_t);
    w.value("swc.counts", std::array<std::size_t, 2>{m_steps, m_split});
    w.value("swc.balances", std::array<Real, 3>{m_wall_impulse, m_bed_impulse, m_outflow});
}

void ConservativeSolver::load_state(io::StateReader &r) {
    r.array_into("swc.X", m_X);
    if (m_X.empty()) throw InputError("shallow_water: a checkpoint without interfaces");
    const std::size_t n = m_X.size() - 1;
    r.array_into("swc.V", m_V, n);
    r.array_into("swc.u", m_u, n);
    r.array_into("swc.id", m_id, n);
    m_next_id = r.value<ParticleId>("swc.next_id");
    const auto ends = r.value<std::array<End, 2>>("swc.ends");
    m_left = ends[0];
    m_right = ends[1];
    m_t = r.value<Real>("swc.time");
    const auto counts = r.value<std::array<std::size_t, 2>>("swc.counts");
    m_steps = counts[0];
    m_split = counts[1];
    const auto balances = r.value<std::array<Real, 3>>("swc.balances");
    m_wall_impulse = balances[0];
    m_bed_impulse = balances[1];
    m_outflow = balances[2];
}

void ConservativeSolver2D::save_state(io::StateWriter &w) const {
    w.array("sw2.x", m_x);
    w.array("sw2.v", m_v);
    w.array("sw2.acc", m_acc);
    for (const auto &[name, col] : scalar_columns(*this)) w.array(name, *col);
    w.array("sw2.id", m_id);
    w.value("sw2.time", m_t);
    w.value("sw2.steps", m_steps);
    w.value("sw2.lmax", m_lmax);
    w.value("sw2.vectors",
            std::array<Vec2, 4>{m_wall_impulse, m_bed_impulse, m_wall_force, m_bed_force});
    w.value("sw2.outflow",
            std::array<Real, 3>{m_outflow_volume, m_outflow_momentum[0], m_outflow_momentum[1]});
}

void ConservativeSolver2D::load_state(io::StateReader &r) {
    r.array_into("sw2.x", m_x);
    const std::size_t n = m_x.size();
    r.array_into("sw2.v", m_v, n);
    r.array_into("sw2.acc", m_acc, n);
    for (const auto &[name, col] : scalar_columns(*this)) r.array_into(name, *col, n);
    r.array_into("sw2.id", m_id, n);
    m_t = r.value<Real>("sw2.time");
    m_steps = r.value<std::size_t>("sw2.steps");
    m_lmax = r.value<Real>("sw2.lmax");
    const auto vectors = r.value<std::array<Vec2, 4>>("sw2.vectors");
    m_wall_impulse = vectors[0];
    m_bed_impulse = vectors[1];
    m_wall_force = vectors[2];
    m_bed_force = vectors[3];
    const auto outflow = r.value<std::array<Real, 3>>("sw2.outflow");
    m_outflow_volume = outflow[0];
    m_outflow_momentum = {outflow[1], outflow[2]};
}

} // namespace particula::shallow_water
