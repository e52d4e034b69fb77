// The SPH factory: case keys to a running simulation, snapshot layout, errors and totals, and
// clear errors for bad input.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "particula/io/config.hpp"
#include "particula/methods/sph/factory.hpp"

using namespace particula;

namespace {

const char *sod_text = R"(
method = "sph"
[domain]
dimension = 1
[initial]
kind = "riemann"
left = { rho = 1.0, v = 0.0, p = 1.0 }
right = { rho = 0.125, v = 0.0, p = 0.1 }
[particles]
count = 64
[time]
end = 0.05
)";

std::unique_ptr<Simulation> make(const std::string &text, std::vector<std::string> set = {}) {
    auto cfg = io::Config::from_string(text, "test.toml", set);
    return sph::make_sph(cfg);
}

bool has_field(const Snapshot &s, const std::string &h5, const std::string &csv) {
    return std::any_of(s.fields.begin(), s.fields.end(), [&](const FieldColumn &f) {
        return f.hdf5_name == h5 && f.csv_name == csv && f.values.size() == s.size();
    });
}

} // namespace

TEST(SphFactory, SodFromCaseKeys) {
    auto sim = make(sod_text);
    EXPECT_EQ(sim->dimension(), 1);
    EXPECT_EQ(sim->particle_count(), 64u + 8u); // equal masses: 8x wider spacing on the right
    while (sim->time() < 0.05) sim->step(0.05);
    EXPECT_DOUBLE_EQ(sim->time(), 0.05);
    const Snapshot s = sim->snapshot();
    for (auto [h5, csv] : {std::pair{"Masses", "m"},
                           {"Densities", "rho"},
                           {"InternalEnergies", "e"},
                           {"Pressures", "p"},
                           {"SmoothingLengths", "h"}})
        EXPECT_TRUE(has_field(s, h5, csv)) << h5;
    ASSERT_EQ(s.curves.size(), 2u); // in 1D the SPH interpolant too
    EXPECT_EQ(s.curves[0].name, "exact");
    EXPECT_EQ(s.curves[0].table.names, (std::vector<std::string>{"x", "rho", "vx", "p", "e"}));
    EXPECT_EQ(s.curves[1].name, "interpolant");
    EXPECT_EQ(s.curves[1].table.names, s.curves[0].table.names);
    EXPECT_EQ(s.curves[1].table.rows(), 4 * s.size() + 1);
    const auto errs = sim->errors();
    ASSERT_EQ(errs.size(), 4u);
    for (const auto &f : errs) {
        ASSERT_TRUE(std::isfinite(f.l1)) << f.field;
        EXPECT_LE(f.l1, f.l2 + 1e-15);
        EXPECT_LE(f.l2, f.linf + 1e-15);
    }
    const auto totals = sim->totals();
    EXPECT_EQ(totals[0].first, "mass");
    EXPECT_NEAR(totals[0].second, 0.5 * 1.0 + 0.5 * 0.125, 1e-12);
}

TEST(SphFactory, EveryCaseKindBuilds) {
    const char *sedov = R"(
[domain]
dimension = 2
[initial]
kind = "sedov"
[particles]
count = 16
)";
    EXPECT_EQ(make(sedov)->dimension(), 2);
    for (const char *kind : {"noh", "gresho", "kelvin_helmholtz"}) {
        const std::string text = std::string("[domain]\ndimension = 2\n[initial]\nkind = \"") +
                                 kind + "\"\n[particles]\ncount = 16\n";
        auto sim = make(text);
        EXPECT_GT(sim->particle_count(), 200u) << kind;
        sim->step(1.0);
        EXPECT_GT(sim->time(), 0) << kind;
    }
    auto tube =
        make(sod_text, {"domain.dimension=3", "particles.lattice=\"bcc\"", "particles.count=16"});
    EXPECT_EQ(tube->dimension(), 3);
}

TEST(SphFactory, BadInputIsAnInputError) {
    for (const char *set :
         {"eos.gamma=1.0", "sph.kernel=\"gaussian\"", "sph.scheme=\"sphenix\"",
          "initial.left.rho=-1.0", "initial.right.p=-0.5", "initial.x0=3.0",
          "sph.viscosity.switch=\"magic\"", "domain.dimension=4", "initial.kind=\"gresho\""})
        EXPECT_THROW(make(sod_text, {set}), InputError) << set;
}

TEST(SphFactory, VariantKeysReachTheSnapshotsSchemeAttributes) {
    // "lecture" names the symmetric scheme, whose default energy form is the neighbour's.
    auto sim = make(sod_text, {"sph.scheme=\"lecture\"", "sph.density=\"continuity\"",
                               "sph.smoothing_length=\"fixed\""});
    const Snapshot s = sim->snapshot();
    auto attr = [&](const std::string &name) {
        for (const auto &[k, v] : s.scheme)
            if (k == name) return v;
        return std::string("missing");
    };
    EXPECT_EQ(attr("Formulation"), "monaghan_1992");
    EXPECT_EQ(attr("Density"), "continuity");
    EXPECT_EQ(attr("SmoothingLength"), "fixed");
    EXPECT_EQ(attr("EnergyEquation"), "neighbour");
    EXPECT_THROW(make(sod_text, {"sph.density=\"sph\""}), InputError);
    EXPECT_THROW(make(sod_text, {"sph.h_fixed=-1.0", "sph.smoothing_length=\"fixed\""}),
                 InputError);
}

TEST(SphFactory, KelvinHelmholtzSmoothRampIsInPressureBalance) {
    // initial.smoothing = L: McNally et al.'s (2012) exponential ramps, built by stretching the
    // lattices along y.  The masses are those of the sharp set-up (total 1 x 0.5 + 2 x 0.5), and
    // the summed density follows the ramp well enough that p = (gamma - 1) rho u stays
    // uniform to the lattice's summation error (a few per cent; the sharp step spreads p by
    // 35% of its value at the interfaces, measured at 64 per side).
    const std::string text = "[domain]\ndimension = 2\n[initial]\nkind = \"kelvin_helmholtz\"\n"
                             "smoothing = 0.025\n[particles]\ncount = 32\n[sph]\n"
                             "kernel = \"wendland_c4\"\n";
    auto sim = make(text);
    const Snapshot s = sim->snapshot();
    const auto field = [&](const std::string &name) {
        for (const auto &f : s.fields)
            if (f.hdf5_name == name) return f.values;
        ADD_FAILURE() << name;
        return std::vector<Real>{};
    };
    const auto m = field("Masses"), p = field("Pressures");
    Real mass = 0, pmin = 1e30, pmax = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        mass += m[i];
        pmin = std::min(pmin, p[i]);
        pmax = std::max(pmax, p[i]);
    }
    EXPECT_NEAR(mass, 1.5, 1e-12);
    EXPECT_LT((pmax - pmin) / 2.5, 0.1) << pmin << " " << pmax;
    EXPECT_THROW(make(text, {"initial.smoothing=0.5"}), InputError);
}

// A key of a choice not taken is refused after the build, naming that choice; under the choice
// it is read with the bounds its table gives (alpha_min may not exceed alpha).
TEST(SphFactory, TimeStepKeys) {
    // The limiter's factor is a power of two (or 0: off); the bins and the limiter belong to
    // individual steps.
    EXPECT_NO_THROW(
        make(sod_text, {"sph.time_steps=\"individual\"", "sph.limiter=8", "sph.time_bins=4"}));
    EXPECT_NO_THROW(make(sod_text, {"sph.time_steps=\"individual\"", "sph.limiter=0"}));
    for (const char *limiter : {"sph.limiter=3", "sph.limiter=1", "sph.limiter=-4"})
        EXPECT_THROW(make(sod_text, {"sph.time_steps=\"individual\"", limiter}), InputError)
            << limiter;
    EXPECT_THROW(make(sod_text, {"sph.time_steps=\"individual\"", "sph.time_bins=0"}), InputError);
    // The pressure ratio across which the limiter's factor is 1: 0 (off) or above 1.
    EXPECT_NO_THROW(make(sod_text, {"sph.time_steps=\"individual\"", "sph.limiter_jump=2"}));
    for (const char *jump : {"sph.limiter_jump=0.5", "sph.limiter_jump=1", "sph.limiter_jump=-2"})
        EXPECT_THROW(make(sod_text, {"sph.time_steps=\"individual\"", jump}), InputError) << jump;
    EXPECT_THROW(make(sod_text, {"sph.time_steps=\"sometimes\""}), InputError);
}

TEST(SphFactory, KeysOfAnotherChoiceNameTheChoice) {
    auto cfg = io::Config::from_string(sod_text, "test.toml", {"sph.viscosity.alpha_min=0.05"});
    cfg.string("method"); // the driver's keys, read as the driver does
    cfg.real("time.end");
    sph::make_sph(cfg);
    try {
        cfg.check_all_used();
        ADD_FAILURE() << "alpha_min without a switch was accepted";
    } catch (const InputError &e) {
        EXPECT_NE(std::string(e.what()).find("used only when sph.viscosity.switch is "
                                             "morris_monaghan or cullen_dehnen (it is none)"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_NO_THROW(
        make(sod_text, {"sph.viscosity.switch=\"cullen_dehnen\"", "sph.viscosity.alpha_min=0.05"}));
    EXPECT_THROW(make(sod_text, {"sph.viscosity.switch=\"cullen_dehnen\"",
                                 "sph.viscosity.alpha=0.5", "sph.viscosity.alpha_min=0.6"}),
                 InputError);
}
