#pragma once
// The distributed SPH simulation: the SPH simulation over the state gathered on rank 0
// (gathered.hpp).  Snapshots, totals and errors are collective: every rank takes them at the
// same outputs, rank 0 gets the whole state and the totals reach every rank.
#include <memory>
#include <vector>

#include <mpi.h>

#include "distributed/factory.hpp"
#include "distributed/gathered.hpp"
#include "simulation_impl.hpp"

namespace particula::sph {

template <int D, class K>
class DistributedSimulation final : public SphSimulation<D, K, distributed::Gathered<D, K>> {
    using Base = SphSimulation<D, K, distributed::Gathered<D, K>>;

public:
    using Base::Base;

    Snapshot snapshot() const override {
        this->solver().gather();
        return Base::snapshot();
    }

    /// The totals of rank 0 (in identifier order), on every rank; then the balance of the last
    /// step (the largest work of a rank over the mean, the rebalances so far) and its
    /// communication (halo particles over all particles, bytes sent, particles migrated).
    std::vector<Total> totals() const override {
        this->solver().gather();
        std::vector<Total> t = Base::totals();
        std::vector<Real> values;
        for (const auto &total : t) values.push_back(total.second);
        MPI_Bcast(values.data(), int(values.size()), MPI_DOUBLE, 0, MPI_COMM_WORLD);
        for (std::size_t k = 0; k < t.size(); ++k) t[k].second = values[k];
        const auto &s = this->solver().distributed();
        t.emplace_back("imbalance", s.imbalance());
        t.emplace_back("rebalances", Real(s.rebalances()));
        // The communication of the last step, over all ranks.
        const auto halo = distributed::sum_all(s.comm().halo);
        t.emplace_back("halo_fraction", Real(halo) / Real(s.global_size()));
        t.emplace_back("bytes_sent", Real(distributed::sum_all(s.comm().bytes_sent)));
        t.emplace_back("migrated", Real(distributed::sum_all(s.comm().migrated)));
        return t;
    }

    /// On rank 0; none elsewhere.
    std::vector<FieldError> errors() const override {
        this->solver().gather();
        return Base::errors();
    }

    /// The arrays are spread over the ranks: no views in place.
    std::vector<StateView> state_views() override { return {}; }
};

template <int D>
std::unique_ptr<Simulation>
make_distributed_simulation(InitialData<D> initial, const Settings &settings,
                            kernels::KernelKind kernel, ExactSolution exact) {
    return kernels::with_kernel<D>(kernel, [&](auto k) -> std::unique_ptr<Simulation> {
        using Kern = decltype(k);
        return std::make_unique<DistributedSimulation<D, Kern>>(std::move(initial), settings,
                                                                std::move(exact));
    });
}

} // namespace particula::sph
