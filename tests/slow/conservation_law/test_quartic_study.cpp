// The convergence study of the quartic case: quartic flux at t = 10, six levels from the case's
// particles.count (what `particula convergence quartic --levels 6` runs), every shock
// treatment.  With shock location the method is second order (Farjoun & Seibold 2009, Fig. 6);
// the merge variant is not monotone from level to level, so the band 1.8 leaves room for that
// scatter, on every doubling and on the least-squares order.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "particula/io/config.hpp"
#include "particula/methods/conservation_law/factory.hpp"

using particula::Real;

namespace {

const std::string quartic_file = std::string(PARTICULA_SOURCE_DIR) + "/cases/quartic.toml";

Real l1_at(int count, const std::string &shocks) {
    auto cfg = particula::io::Config::from_file(
        quartic_file,
        {"particles.count=" + std::to_string(count), "conservation_law.shocks=\"" + shocks + "\""});
    auto sim = particula::conservation_law::make_conservation_law(cfg);
    while (sim->time() < 10) sim->step(10);
    return sim->errors().at(0).l1;
}

} // namespace

TEST(QuarticStudy, SixLevelsEveryTreatment) {
    auto base_cfg = particula::io::Config::from_file(quartic_file);
    const int base = int(base_cfg.integer("particles.count"));
    for (const std::string shocks : {"merge", "envelope", "shock_particles"}) {
        std::vector<Real> lx, ly;
        for (int k = 0; k < 6; ++k) {
            const int n = base << k;
            const Real e = l1_at(n, shocks);
            ASSERT_TRUE(std::isfinite(e));
            lx.push_back(std::log2(Real(n)));
            ly.push_back(std::log2(e));
        }
        Real sx = 0, sy = 0, sxx = 0, sxy = 0;
        for (std::size_t k = 0; k < lx.size(); ++k) {
            sx += lx[k];
            sy += ly[k];
            sxx += lx[k] * lx[k];
            sxy += lx[k] * ly[k];
        }
        const Real n = Real(lx.size());
        const Real order = -(n * sxy - sx * sy) / (n * sxx - sx * sx);
        EXPECT_GE(order, 1.8) << shocks;
        for (std::size_t k = 1; k < ly.size(); ++k)
            EXPECT_GE(ly[k - 1] - ly[k], 1.8) << shocks << " count " << (base << (k - 1));
    }
}
