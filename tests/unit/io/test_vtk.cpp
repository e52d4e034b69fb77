// The .vtu files read back by an independent reader (meshio, Debian's python3-meshio): every
// array holds exactly the values written, under the names of the field descriptors.
#include "particula/io/vtk.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "particula/io/process.hpp"

using namespace particula;
namespace fs = std::filesystem;

namespace {

/// Particles whose values need all 17 digits, and a few extreme ones.
Snapshot example(int dimension, std::size_t n) {
    Snapshot s;
    s.time = 1.0 / 3.0;
    s.dimension = dimension;
    std::vector<Real> rho(n), m(n), h(n), e(n), p(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Real t = (Real(i) + 0.1) / Real(n);
        std::array<Real, 3> x{std::sin(7 * t), t * t / 3, 0};
        if (dimension == 3) x[2] = -std::exp(-t) / 7;
        s.coordinates.push_back(x);
        s.velocities.push_back({std::cos(t) / 3, -t, dimension == 3 ? 1e-300 * t : 0});
        s.ids.push_back(ParticleId(3 * i + 1));
        rho[i] = 1 + std::sqrt(t);
        m[i] = 1e-7 / 3 * (1 + t);
        h[i] = std::cbrt(m[i] / rho[i]);
        e[i] = 2.5 / (1 + t);
        p[i] = (5.0 / 3 - 1) * rho[i] * e[i];
    }
    rho[0] = 0.1; // short numbers survive too
    s.add(fields::masses, m);
    s.add(fields::densities, rho);
    s.add(fields::smoothing_lengths, h);
    s.add(fields::internal_energies, e);
    s.add(fields::pressures, p);
    if (dimension == 3) s.add(fields::viscosity_parameters, std::vector<Real>(n, 0.1));
    return s;
}

struct Dump {
    std::map<std::string, std::vector<double>> arrays; ///< "<kind> <name>" -> values
    std::map<std::string, int> components;
};

Dump read_with_meshio(const fs::path &vtu) {
    const fs::path out = vtu.parent_path() / "dump.txt";
    const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    const int rc = io::run_program(
        {python, PARTICULA_SOURCE_DIR "/tests/unit/io/read_vtu.py", vtu.string(), out.string()});
    EXPECT_EQ(rc, 0) << "meshio could not read " << vtu << " (scripts/setup installs "
                     << "python3-meshio)";
    Dump d;
    std::ifstream in(out);
    for (std::string text; std::getline(in, text);) {
        std::istringstream line(text);
        std::string kind, name;
        int comps = 0;
        line >> kind >> name >> comps;
        std::vector<double> &v = d.arrays[kind + " " + name];
        d.components[kind + " " + name] = comps;
        for (std::string word; line >> word;) v.push_back(std::strtod(word.c_str(), nullptr));
    }
    return d;
}

std::vector<double> flat(const std::vector<std::array<Real, 3>> &xyz) {
    std::vector<double> out;
    for (const auto &x : xyz) out.insert(out.end(), x.begin(), x.end());
    return out;
}

void expect_array(const Dump &d, const std::string &key, const std::vector<double> &expected,
                  int components) {
    ASSERT_TRUE(d.arrays.count(key)) << key << " is missing";
    EXPECT_EQ(d.components.at(key), components) << key;
    EXPECT_EQ(d.arrays.at(key), expected) << key; // exact: binary doubles, repr round-trips
}

void round_trip(int dimension) {
    const fs::path dir =
        fs::temp_directory_path() / ("particula vtk 'round' trip " + std::to_string(dimension));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::size_t n = 37;
    const Snapshot s = example(dimension, n);
    const fs::path vtu = dir / "snapshot 0001.vtu";
    io::write_snapshot_vtu(vtu, s);
    const Dump d = read_with_meshio(vtu);

    expect_array(d, "points Points", flat(s.coordinates), 3);
    expect_array(d, std::string("point ") + std::string(fields::velocities.vtk_name),
                 flat(s.velocities), 3);
    expect_array(d, std::string("point ") + std::string(fields::particle_ids.vtk_name),
                 std::vector<double>(s.ids.begin(), s.ids.end()), 1);
    for (const auto &f : s.fields) expect_array(d, "point " + std::string(f.vtk_name), f.values, 1);
    // Nothing else among the point data.
    std::size_t point_arrays = 0;
    for (const auto &[key, values] : d.arrays) point_arrays += key.rfind("point ", 0) == 0;
    EXPECT_EQ(point_arrays, s.fields.size() + 2);
    // One vertex cell per particle, in order.
    std::vector<double> conn(n);
    for (std::size_t i = 0; i < n; ++i) conn[i] = double(i);
    expect_array(d, "cell vertex", conn, 1);
    expect_array(d, "field TimeValue", {s.time}, 1);
    fs::remove_all(dir);
}

} // namespace

TEST(Vtk, TwoDimensionalSnapshotReadsBackExactlyWithMeshio) { round_trip(2); }

TEST(Vtk, ThreeDimensionalSnapshotReadsBackExactlyWithMeshio) { round_trip(3); }

TEST(Vtk, PvdListsTheSnapshotsWithTheirTimes) {
    const fs::path dir = fs::temp_directory_path() / "particula_pvd";
    fs::remove_all(dir);
    fs::create_directories(dir);
    auto writer = io::make_vtk_writer(dir, {});
    Snapshot s = example(2, 3);
    writer->write(0, s);
    s.time = 0.75;
    writer->write(4, s);
    writer->finish();
    EXPECT_TRUE(fs::exists(dir / "snapshot_0000.vtu"));
    EXPECT_TRUE(fs::exists(dir / "snapshot_0004.vtu"));
    std::ifstream in(dir / "snapshots.pvd");
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NE(text.str().find("timestep=\"0.33333333333333331\" group=\"\" part=\"0\" "
                              "file=\"snapshot_0000.vtu\""),
              std::string::npos)
        << text.str();
    EXPECT_NE(text.str().find("timestep=\"0.75\" group=\"\" part=\"0\" file=\"snapshot_0004.vtu\""),
              std::string::npos)
        << text.str();
    fs::remove_all(dir);
}
