#include "particula/io/csv.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

using namespace particula;

TEST(Csv, SnapshotColumnsAreNamedAndRoundTrip) {
    Snapshot s;
    s.dimension = 2;
    s.coordinates = {{0.1, 0.2, 0}, {1.0 / 3.0, -2e-17, 0}};
    s.velocities = {{1, 2, 0}, {3, 4, 0}};
    s.ids = {1, 2};
    s.add(fields::densities, {1.25, 0.1});
    const std::string text = io::snapshot_csv(s);
    EXPECT_EQ(text.substr(0, text.find('\n')), "x,y,vx,vy,rho");
    const auto dir = std::filesystem::temp_directory_path() / "particula_test_csv";
    std::filesystem::create_directories(dir);
    io::write_snapshot_csv(dir / "s.csv", s);
    const Table t = io::read_table_csv(dir / "s.csv");
    ASSERT_EQ(t.rows(), 2u);
    EXPECT_EQ(t.column("x")[1], 1.0 / 3.0); // 17 digits: exact round trip
    EXPECT_EQ(t.column("y")[1], -2e-17);
    EXPECT_EQ(t.column("rho")[0], 1.25);
    // Nothing but the file itself is left in the directory (no temporary names).
    std::size_t files = 0;
    for ([[maybe_unused]] const auto &e : std::filesystem::directory_iterator(dir)) ++files;
    EXPECT_EQ(files, 1u);
    std::filesystem::remove_all(dir);
}

TEST(Csv, ReadRejectsMalformedRows) {
    const auto file = std::filesystem::temp_directory_path() / "particula_bad.csv";
    {
        std::ofstream out(file);
        out << "x,u\n1,2\n3\n";
    }
    EXPECT_THROW(io::read_table_csv(file), IoError);
    std::filesystem::remove(file);
}
