#include "particula/io/hdf5_snapshot.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <hdf5.h>

using namespace particula;

namespace {

Snapshot example(std::size_t n) {
    Snapshot s;
    s.time = 0.125;
    s.dimension = 3;
    s.box_lo = {-0.5, 0, 0};
    s.box_size = {1, 2, 3};
    s.periodic = {true, false, true};
    std::vector<Real> rho(n), h(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Real x = Real(i) / Real(n);
        s.coordinates.push_back({x, 2 * x, 3 * x});
        s.velocities.push_back({-x, x * x, 1.0 / 3.0});
        s.ids.push_back(i + 1);
        rho[i] = 1 + x;
        h[i] = 0.01 * (1 + x);
    }
    s.add(fields::densities, rho);
    s.add(fields::smoothing_lengths, h);
    return s;
}

} // namespace

TEST(Hdf5Snapshot, RoundTripThroughTheHdf5Library) {
    const auto file = std::filesystem::temp_directory_path() / "particula_roundtrip.h5";
    Snapshot s = example(100000); // more than one chunk
    s.step = 7;
    io::write_snapshot_hdf5(file, s, {"sph", "test", "x = 1\n", "0.1", "abc", "g++"});
    const Snapshot r = io::read_snapshot_hdf5(file);
    EXPECT_EQ(r.time, s.time);
    EXPECT_EQ(r.step, 7u);
    EXPECT_EQ(r.dimension, 3);
    EXPECT_EQ(r.box_size, s.box_size);
    EXPECT_EQ(r.box_lo, s.box_lo);
    // Stored relative to the box origin: back to within one rounding of the origin's size.
    ASSERT_EQ(r.coordinates.size(), s.coordinates.size());
    for (std::size_t i = 0; i < s.size(); ++i)
        for (std::size_t a = 0; a < 3; ++a)
            ASSERT_NEAR(r.coordinates[i][a], s.coordinates[i][a],
                        4e-16 * (1 + std::abs(s.coordinates[i][a])));
    EXPECT_EQ(r.velocities, s.velocities);
    EXPECT_EQ(r.ids, s.ids);
    ASSERT_EQ(r.fields.size(), 2u);
    for (const auto &f : r.fields) {
        const auto &orig = f.hdf5_name == "Densities" ? s.fields[0] : s.fields[1];
        EXPECT_EQ(f.values, orig.values);
        EXPECT_EQ(f.csv_name, orig.csv_name);
    }
    std::filesystem::remove(file);
}

TEST(Hdf5Snapshot, SwiftLayoutThatYtAndSwiftsimioRead) {
    const auto file = std::filesystem::temp_directory_path() / "particula_layout.h5";
    io::write_snapshot_hdf5(file, example(10), {"sph", "test", "", "0.1", "abc", "g++"});
    hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    for (const char *g : {"/Header", "/Units", "/RuntimePars", "/Policy", "/Parameters",
                          "/HydroScheme", "/SubgridScheme", "/Cosmology", "/Code", "/PartType0"})
        EXPECT_GT(H5Lexists(f, g, H5P_DEFAULT), 0) << g;
    for (const char *d :
         {"/PartType0/Coordinates", "/PartType0/Velocities", "/PartType0/ParticleIDs",
          "/PartType0/Densities", "/PartType0/SmoothingLength", "/PartType0/Density"})
        EXPECT_GT(H5Lexists(f, d, H5P_DEFAULT), 0) << d;
    hid_t header = H5Gopen2(f, "/Header", H5P_DEFAULT);
    for (const char *a : {"Code", "BoxSize", "Dimension", "Time", "NumPart_ThisFile",
                          "NumFilesPerSnapshot", "Scale-factor", "Redshift"})
        EXPECT_GT(H5Aexists(header, a), 0) << a;
    // Code is a fixed-length string (yt decodes it as bytes).
    hid_t code = H5Aopen(header, "Code", H5P_DEFAULT);
    hid_t type = H5Aget_type(code);
    EXPECT_EQ(H5Tis_variable_str(type), 0);
    char buf[16] = {};
    hid_t mem = H5Tcopy(H5T_C_S1);
    H5Tset_size(mem, H5Tget_size(type) + 1);
    H5Aread(code, mem, buf);
    EXPECT_STREQ(buf, "SWIFT");
    H5Tclose(mem);
    H5Tclose(type);
    H5Aclose(code);
    // Coordinates are N x 3 with checksums.
    hid_t ds = H5Dopen2(f, "/PartType0/Coordinates", H5P_DEFAULT);
    hid_t space = H5Dget_space(ds);
    hsize_t dims[2];
    EXPECT_EQ(H5Sget_simple_extent_ndims(space), 2);
    H5Sget_simple_extent_dims(space, dims, nullptr);
    EXPECT_EQ(dims[1], 3u);
    hid_t plist = H5Dget_create_plist(ds);
    bool fletcher = false;
    for (int i = 0; i < H5Pget_nfilters(plist); ++i) {
        unsigned flags;
        size_t nelem = 0;
        unsigned config;
        if (H5Pget_filter2(plist, unsigned(i), &flags, &nelem, nullptr, 0, nullptr, &config) ==
            H5Z_FILTER_FLETCHER32)
            fletcher = true;
    }
    EXPECT_TRUE(fletcher);
    H5Pclose(plist);
    H5Sclose(space);
    H5Dclose(ds);
    H5Gclose(header);
    H5Fclose(f);
    std::filesystem::remove(file);
}

TEST(Hdf5Snapshot, UnreadableFilesGiveAClearError) {
    const auto file = std::filesystem::temp_directory_path() / "particula_not_hdf5.h5";
    {
        std::ofstream out(file);
        out << "not an hdf5 file";
    }
    try {
        io::read_snapshot_hdf5(file);
        FAIL() << "no error";
    } catch (const IoError &e) {
        EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos);
    }
    EXPECT_THROW(io::read_snapshot_hdf5("/nonexistent.h5"), IoError);
    std::filesystem::remove(file);
}

TEST(Hdf5Snapshot, EmptySnapshotIsValid) {
    const auto file = std::filesystem::temp_directory_path() / "particula_empty.h5";
    Snapshot s;
    io::write_snapshot_hdf5(file, s, {});
    EXPECT_EQ(io::read_snapshot_hdf5(file).size(), 0u);
    std::filesystem::remove(file);
}

TEST(Hdf5Snapshot, ADatasetNoDescriptorNamesIsAnError) {
    const auto file = std::filesystem::temp_directory_path() / "particula_unknown_field.h5";
    io::write_snapshot_hdf5(file, example(4), {});
    {
        hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
        const hsize_t n = 4;
        hid_t space = H5Screate_simple(1, &n, nullptr);
        const double values[4] = {1, 2, 3, 4};
        hid_t ds = H5Dcreate2(f, "/PartType0/Temperatures", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT,
                              H5P_DEFAULT, H5P_DEFAULT);
        H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values);
        H5Dclose(ds);
        H5Sclose(space);
        H5Fclose(f);
    }
    try {
        io::read_snapshot_hdf5(file);
        FAIL() << "no error";
    } catch (const IoError &e) {
        EXPECT_NE(std::string(e.what()).find("PartType0/Temperatures"), std::string::npos)
            << e.what();
    }
    std::filesystem::remove(file);
}
