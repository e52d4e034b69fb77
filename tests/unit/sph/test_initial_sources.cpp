// SPH initial data of one's own: fields as expressions of x, y, z on a lattice, and particles
// read from a snapshot in the SWIFT layout.  A Gresho vortex written as expressions is the
// built-in one bit for bit; a run started from its own t = 0 snapshot is the original run bit
// for bit; bad expressions and bad files are input errors naming the key.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <unistd.h>

#include "initial_sources.hpp"
#include "particula/io/config.hpp"
#include "particula/io/hdf5_snapshot.hpp"
#include "particula/kernels/kernels.hpp"
#include "particula/methods/sph/factory.hpp"
#include "particula/methods/sph/simulation.hpp"

using namespace particula;
namespace fs = std::filesystem;

namespace {

std::unique_ptr<Simulation> make(const std::string &text, std::vector<std::string> set = {}) {
    auto cfg = io::Config::from_string(text, "test.toml", set);
    auto sim = sph::make_sph(cfg);
    cfg.check_all_used();
    return sim;
}

void run_to(Simulation &sim, Real t) {
    while (sim.time() < t) sim.step(t);
}

/// Every particle column of two snapshots equal bit for bit.
void expect_identical(const Snapshot &a, const Snapshot &b) {
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.ids, b.ids);
    EXPECT_EQ(a.coordinates, b.coordinates);
    EXPECT_EQ(a.velocities, b.velocities);
    ASSERT_EQ(a.fields.size(), b.fields.size());
    for (std::size_t k = 0; k < a.fields.size(); ++k)
        EXPECT_EQ(a.fields[k].values, b.fields[k].values) << a.fields[k].hdf5_name;
}

/// The largest difference between two snapshots' columns, relative to each column's largest
/// magnitude.
Real largest_difference(const Snapshot &a, const Snapshot &b) {
    EXPECT_EQ(a.size(), b.size());
    EXPECT_EQ(a.ids, b.ids);
    Real worst = 0;
    auto compare = [&](auto value_a, auto value_b) {
        Real scale = 0, diff = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            scale = std::max(scale, std::abs(value_a(i)));
            diff = std::max(diff, std::abs(value_a(i) - value_b(i)));
        }
        worst = std::max(worst, scale > 0 ? diff / scale : diff);
    };
    for (std::size_t c = 0; c < 3; ++c) {
        compare([&](std::size_t i) { return a.coordinates[i][c]; },
                [&](std::size_t i) { return b.coordinates[i][c]; });
        compare([&](std::size_t i) { return a.velocities[i][c]; },
                [&](std::size_t i) { return b.velocities[i][c]; });
    }
    for (std::size_t k = 0; k < a.fields.size(); ++k)
        compare([&](std::size_t i) { return a.fields[k].values[i]; },
                [&](std::size_t i) { return b.fields[k].values[i]; });
    return worst;
}

const std::vector<Real> &field(const Snapshot &s, const std::string &h5) {
    for (const auto &f : s.fields)
        if (f.hdf5_name == h5) return f.values;
    throw std::runtime_error("no field " + h5);
}

// Gresho & Chan's vortex as the built-in set-up computes it (rho = 1, no pressure offset):
// R is the distance to the centre (0.5, 0.5), v_phi(R) the triangle, p(R) in closed form.
const std::string R = "sqrt((x - 0.5)^2 + (y - 0.5)^2)";
const std::string vphi =
    "(" + R + " < 0.2 ? 5 * " + R + " : " + R + " < 0.4 ? 2 - 5 * " + R + " : 0)";
const std::string pressure = R + " < 0.2 ? 5 + 12.5 * " + R + " * " + R + " : " + R +
                             " < 0.4 ? 9 + 12.5 * " + R + " * " + R + " - 20 * " + R +
                             " + 4 * log(" + R + " / 0.2) : 3 + 4 * log(2)";

std::string gresho_expression() {
    return "[domain]\ndimension = 2\nlo = [0, 0]\nhi = [1, 1]\n[initial]\nkind = \"expression\"\n"
           "density = \"1\"\nvx = \"-" +
           vphi + " * (y - 0.5) / " + R + "\"\nvy = \"" + vphi + " * (x - 0.5) / " + R +
           "\"\npressure = \"" + pressure + "\"\n[particles]\ncount = 24\n";
}

const char *gresho_built_in =
    "[domain]\ndimension = 2\n[initial]\nkind = \"gresho\"\n[particles]\ncount = 24\n";

/// A temporary directory, removed at the end of the test.
struct TempDir {
    fs::path path = fs::temp_directory_path() /
                    ("particula_initial_" + std::to_string(::getpid()) + "_" +
                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    TempDir() { fs::create_directories(path); }
    ~TempDir() { fs::remove_all(path); }
};

std::string file_case(int dimension, const fs::path &file, const char *boundary,
                      const std::string &settings = "") {
    return "[domain]\ndimension = " + std::to_string(dimension) + "\nboundary = \"" + boundary +
           "\"\n[initial]\nkind = \"file\"\nfile = \"" + file.string() + "\"\n" + settings;
}

/// `original` and the run started from its own t = 0 snapshot, both at t = 0.
struct TwoRuns {
    std::unique_ptr<Simulation> original, from_file;
};

TwoRuns start_from_own_snapshot(const std::string &original, int dimension, const char *boundary,
                                const std::string &settings = "") {
    TempDir dir;
    TwoRuns runs;
    runs.original = make(original);
    const fs::path file = dir.path / "snapshot_0000.h5";
    io::write_snapshot_hdf5(file, runs.original->snapshot(), io::SnapshotInfo{});
    runs.from_file = make(file_case(dimension, file, boundary, settings));
    return runs;
}

/// Both runs the same bit for bit at t = 0 and at t_end.
void expect_restart_from_snapshot_identical(const std::string &original, int dimension,
                                            const char *boundary, Real t_end) {
    SCOPED_TRACE(original);
    auto runs = start_from_own_snapshot(original, dimension, boundary);
    expect_identical(runs.original->snapshot(), runs.from_file->snapshot());
    run_to(*runs.original, t_end);
    run_to(*runs.from_file, t_end);
    expect_identical(runs.original->snapshot(), runs.from_file->snapshot());
}

} // namespace

TEST(SphInitialExpression, GreshoAsExpressionsIsTheBuiltInToRoundOff) {
    // The same lattice, masses and smoothing lengths; velocities and energies computed by the
    // expression interpreter rather than compiled code (which may fuse multiply-adds) agree
    // to a few units of round-off, and stay within round-off amplified by the run's ~100 steps.
    auto built_in = make(gresho_built_in);
    auto own = make(gresho_expression());
    const Snapshot a = built_in->snapshot(), b = own->snapshot();
    EXPECT_EQ(a.coordinates, b.coordinates);
    EXPECT_EQ(field(a, "Masses"), field(b, "Masses"));
    EXPECT_LT(largest_difference(a, b), 1e-14);
    run_to(*built_in, 0.02);
    run_to(*own, 0.02);
    EXPECT_LT(largest_difference(built_in->snapshot(), own->snapshot()), 1e-10);
}

TEST(SphInitialExpression, MassesFollowTheDensity) {
    // rho = 1 + 0.5 sin(2 pi x) on N points of [0, 1): m_i = rho(x_i) / N; the total is the
    // midpoint rule of a periodic trigonometric polynomial, exact to round-off.
    const char *wave = R"toml(
[domain]
dimension = 1
lo = [0]
hi = [1]
[initial]
kind = "expression"
density = "1 + 0.5 * sin(2 * pi * x)"
vx = "0.1 * sin(2 * pi * x)"
internal_energy = "2"
[particles]
count = 100
)toml";
    auto sim = make(wave);
    const Snapshot s = sim->snapshot();
    ASSERT_EQ(s.size(), 100u);
    const auto &m = field(s, "Masses");
    const auto &u = field(s, "InternalEnergies");
    Real total = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        const Real x = s.coordinates[i][0];
        EXPECT_DOUBLE_EQ(m[i], (1 + 0.5 * std::sin(2 * std::numbers::pi * x)) / 100);
        EXPECT_DOUBLE_EQ(s.velocities[i][0], 0.1 * std::sin(2 * std::numbers::pi * x));
        EXPECT_EQ(u[i], 2);
        total += m[i];
    }
    EXPECT_NEAR(total, 1, 1e-14);
}

TEST(SphInitialExpression, ThreeDimensionalWaveRunsOnEveryLattice) {
    const char *wave3 = R"toml(
[domain]
dimension = 3
lo = [0, 0, 0]
hi = [1, 0.25, 0.25]
[initial]
kind = "expression"
density = "1 + 0.01 * sin(2 * pi * x)"
vx = "0.01 * sin(2 * pi * x)"
vy = "0"
vz = "0.001 * cos(2 * pi * y)"
pressure = "1 / 1.4 + 0.01 * sin(2 * pi * x)"
[particles]
count = 16
)toml";
    for (const char *lattice : {"\"cubic\"", "\"bcc\""}) {
        auto sim = make(wave3, {std::string("particles.lattice=") + lattice});
        EXPECT_EQ(sim->particle_count(),
                  std::string(lattice) == "\"bcc\"" ? 2u * 13 * 3 * 3 : 16u * 4 * 4)
            << lattice;
        sim->step(1);
        EXPECT_GT(sim->time(), 0);
    }
}

TEST(SphInitialExpression, BadExpressionsAreInputErrors) {
    const std::string base = "[domain]\ndimension = 1\n[initial]\nkind = \"expression\"\n"
                             "density = \"1\"\npressure = \"1\"\n[particles]\ncount = 20\n";
    auto message = [&](std::vector<std::string> set) {
        try {
            make(base, set);
        } catch (const InputError &e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(message({"initial.density=\"x\""}).find("initial.density"), std::string::npos);
    EXPECT_NE(message({"initial.density=\"x\""}).find("> 0"), std::string::npos);
    EXPECT_NE(message({"initial.pressure=\"-1\""}).find("initial.pressure"), std::string::npos);
    EXPECT_NE(message({"initial.vx=\"1/0\""}).find("initial.vx"), std::string::npos);
    EXPECT_NE(message({"initial.vx=\"w\""}).find("initial.vx"), std::string::npos);
    EXPECT_NE(message({"initial.vy=\"1\""}).find("initial.vy"), std::string::npos); // 1D
    // Pressure or energy, not both.
    EXPECT_NE(message({"initial.internal_energy=\"1\""}).find("initial.pressure"),
              std::string::npos);
    // An isothermal gas takes neither.
    const std::string isothermal =
        message({"initial.internal_energy=\"1\"", "eos.kind=\"isothermal\""});
    EXPECT_NE(isothermal.find("initial.internal_energy"), std::string::npos) << isothermal;
    EXPECT_NE(isothermal.find("eos.kind"), std::string::npos) << isothermal;
}

const char *sod_unit_tube = R"toml(
[domain]
dimension = 1
lo = [0]
hi = [1]
[initial]
kind = "riemann"
x0 = 0.5
left = { rho = 1.0, v = 0.0, p = 1.0 }
right = { rho = 0.125, v = 0.0, p = 0.1 }
[particles]
count = 64
)toml";

TEST(SphInitialFile, ARunFromItsOwnInitialSnapshotIsTheSameRunBitForBit) {
    // Sod in 1D between walls, on [0, 1] (the snapshot stores positions relative to the box's
    // lower corner, which is exact for a corner at 0), and the Gresho vortex (periodic).
    expect_restart_from_snapshot_identical(sod_unit_tube, 1, "walls", 0.05);
    expect_restart_from_snapshot_identical(gresho_built_in, 2, "periodic", 0.02);
}

TEST(SphInitialFile, A2DTubeFromItsOwnSnapshotAgreesToRoundOff) {
    // Walls along x, periodic across (recorded in the snapshot), a viscosity switch.  The first
    // h-rho solve of the original starts from the lattice's guess and the restarted one from
    // the converged h: at the density jump they gather different neighbour candidates, so
    // densities there may differ in the last bit; everything else is the same particles.
    const std::string settings = "[sph]\nviscosity.switch = \"cullen_dehnen\"\n";
    std::string tube = std::string(sod_unit_tube) + settings;
    tube.replace(tube.find("dimension = 1"), 13, "dimension = 2");
    tube.replace(tube.find("lo = [0]"), 8, "lo = [0, 0]");
    tube.replace(tube.find("hi = [1]"), 8, "hi = [1, 0.125]");
    tube.replace(tube.find("count = 64"), 10, "count = 24");
    auto runs = start_from_own_snapshot(tube, 2, "walls", settings);
    const Snapshot a = runs.original->snapshot(), b = runs.from_file->snapshot();
    EXPECT_EQ(a.coordinates, b.coordinates);
    EXPECT_EQ(a.velocities, b.velocities);
    EXPECT_EQ(field(a, "Masses"), field(b, "Masses"));
    EXPECT_EQ(field(a, "SmoothingLengths"), field(b, "SmoothingLengths"));
    EXPECT_LT(largest_difference(a, b), 4e-16);
    run_to(*runs.original, 0.02);
    run_to(*runs.from_file, 0.02);
    EXPECT_LT(largest_difference(runs.original->snapshot(), runs.from_file->snapshot()), 1e-12);
}

TEST(SphInitialFile, MissingAndIllFormedFilesAreInputErrors) {
    TempDir dir;
    auto message = [&](const fs::path &file, int dimension = 1) {
        try {
            make(file_case(dimension, file, "walls"));
        } catch (const InputError &e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string missing = message(dir.path / "absent.h5");
    EXPECT_NE(missing.find("initial.file"), std::string::npos) << missing;
    EXPECT_NE(missing.find("no such file"), std::string::npos) << missing;
    const fs::path text = dir.path / "text.h5";
    std::ofstream(text) << "not HDF5\n";
    EXPECT_NE(message(text).find("cannot open it as an HDF5 file"), std::string::npos);
    // A 2D snapshot read as 1D names the dimension to set.
    auto sim = make(gresho_built_in);
    const fs::path two = dir.path / "gresho.h5";
    io::write_snapshot_hdf5(two, sim->snapshot(), io::SnapshotInfo{});
    const std::string wrong = message(two, 1);
    EXPECT_NE(wrong.find("domain.dimension"), std::string::npos) << wrong;
    EXPECT_NE(wrong.find("set domain.dimension = 2"), std::string::npos) << wrong;
    // The file's box replaces domain.lo and domain.hi, and there is no lattice to count.
    for (const char *set : {"domain.lo=[0, 0]", "particles.count=10"})
        EXPECT_THROW(make(file_case(2, two, "periodic"), {set}), InputError) << set;
    EXPECT_EQ(make(file_case(2, two, "periodic"))->particle_count(), sim->particle_count());
}

/// The rms and the largest relative deviation of the SPH densities of equal-mass particles at
/// the given points of the unit square from their mean (a uniform gas).
std::pair<Real, Real> density_scatter(std::vector<Vec<2>> points, bool walls) {
    sph::InitialData<2> ic;
    ic.box = Box<2>(Vec<2>{{0, 0}}, Vec<2>{{1, 1}}, {!walls, !walls});
    const auto kind = walls ? sph::Boundary::wall : sph::Boundary::periodic;
    ic.boundary = {kind, kind};
    const std::size_t n = points.size();
    ic.x = std::move(points);
    ic.v.assign(n, Vec<2>{});
    ic.m.assign(n, 1.0 / Real(n));
    ic.e.assign(n, 1.0);
    ic.h.assign(n, 1.2 / std::sqrt(Real(n)));
    const Snapshot s =
        sph::make_simulation<2>(ic, sph::Settings{}, kernels::kernel_kind<kernels::CubicSpline>)
            ->snapshot();
    const auto &rho = field(s, "Densities");
    Real mean = 0, var = 0, worst = 0;
    for (Real r : rho) mean += r / Real(n);
    for (Real r : rho) {
        var += (r / mean - 1) * (r / mean - 1) / Real(n);
        worst = std::max(worst, std::abs(r / mean - 1));
    }
    return {std::sqrt(var), worst};
}

TEST(SphInitialExpression, TheRelaxedLatticeIsAGlass) {
    // The glass: every point inside the box, none closer than half the mean spacing d to
    // another, the same on every run, and the SPH densities of a uniform gas on it about ten
    // times closer to uniform than on its random start (no lattice symmetry cancels the
    // kernel sums' errors on either).
    for (const bool walls : {false, true}) {
        SCOPED_TRACE(walls ? "walls" : "periodic");
        const std::string text =
            std::string("[domain]\ndimension = 2\nlo = [0, 0]\nhi = [1, 1]\nboundary = \"") +
            (walls ? "walls" : "periodic") +
            "\"\n[initial]\nkind = \"expression\"\ndensity = \"1\"\npressure = \"1\"\n"
            "[particles]\ncount = 24\nlattice = \"relaxed\"\n";
        const Snapshot a = make(text)->snapshot(), b = make(text)->snapshot();
        EXPECT_EQ(a.coordinates, b.coordinates);
        ASSERT_EQ(a.size(), 24u * 24u);
        const Real d = 1.0 / 24;
        Real closest = 1;
        for (std::size_t i = 0; i < a.size(); ++i) {
            for (int k = 0; k < 2; ++k) {
                EXPECT_GE(a.coordinates[i][k], 0);
                EXPECT_LT(a.coordinates[i][k], 1);
            }
            for (std::size_t j = 0; j < i; ++j) {
                Real r2 = 0;
                for (int k = 0; k < 2; ++k) {
                    Real dx = std::abs(a.coordinates[i][k] - a.coordinates[j][k]);
                    if (!walls) dx = std::min(dx, 1 - dx);
                    r2 += dx * dx;
                }
                closest = std::min(closest, std::sqrt(r2));
            }
        }
        EXPECT_GT(closest, 0.5 * d);
        const Box<2> box(Vec<2>{{0, 0}}, Vec<2>{{1, 1}}, {!walls, !walls});
        const auto [rms_random, max_random] =
            density_scatter(sph::relaxed_points<2>(box, d, 0), walls);
        const auto [rms_glass, max_glass] = density_scatter(sph::relaxed_points<2>(box, d), walls);
        EXPECT_LT(rms_glass, rms_random / 8);
        EXPECT_LT(max_glass, max_random / 5);
        std::printf("%s: closest pair %.2f d; density rms %.2f %% (random start %.1f %%), "
                    "max %.1f %% (%.0f %%)\n",
                    walls ? "walls" : "periodic", closest / d, 100 * rms_glass, 100 * rms_random,
                    100 * max_glass, 100 * max_random);
    }
    EXPECT_THROW(make(gresho_built_in, {"particles.lattice=\"relaxed\""}), InputError);
}
