// The field registry (core/fields.hpp) and what the HDF5 writer makes of it: every descriptor is
// found by its dataset name, no two fields share a name in any format, and each dataset carries
// its descriptor's description, CSV name and SWIFT unit exponents.
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <hdf5.h>

#include "particula/core/fields.hpp"
#include "particula/io/hdf5_snapshot.hpp"

using namespace particula;

namespace {

bool is_vector_or_id(const FieldDescriptor &f) {
    return &f == &fields::coordinates || &f == &fields::velocities || &f == &fields::particle_ids;
}

float float_attr(hid_t ds, const char *name) {
    float value = -99;
    hid_t attr = H5Aopen(ds, name, H5P_DEFAULT);
    EXPECT_GE(attr, 0) << name;
    H5Aread(attr, H5T_NATIVE_FLOAT, &value);
    H5Aclose(attr);
    return value;
}

std::string string_attr(hid_t ds, const char *name) {
    if (H5Aexists(ds, name) <= 0) return "<none>";
    hid_t attr = H5Aopen(ds, name, H5P_DEFAULT);
    hid_t type = H5Aget_type(attr);
    std::string value(H5Tget_size(type), '\0');
    H5Aread(attr, type, value.data());
    H5Tclose(type);
    H5Aclose(attr);
    return value.substr(0, value.find('\0'));
}

} // namespace

TEST(Fields, EveryNameIsUniqueAndFoundByItsDatasetName) {
    std::set<std::string_view> hdf5, csv, vtk;
    for (const FieldDescriptor *f : fields::all) {
        EXPECT_TRUE(hdf5.insert(f->hdf5_name).second) << f->hdf5_name;
        EXPECT_TRUE(vtk.insert(f->vtk_name).second) << f->vtk_name;
        if (!is_vector_or_id(*f)) {
            EXPECT_FALSE(f->csv_name.empty()) << f->hdf5_name;
            EXPECT_TRUE(csv.insert(f->csv_name).second) << f->csv_name;
        }
        EXPECT_FALSE(f->description.empty()) << f->hdf5_name;
        EXPECT_EQ(fields::find_hdf5(f->hdf5_name), f);
    }
    EXPECT_EQ(fields::find_hdf5("NoSuchField"), nullptr);
}

TEST(Fields, Hdf5DatasetsCarryTheirDescriptors) {
    const auto file = std::filesystem::temp_directory_path() / "particula_fields.h5";
    Snapshot s;
    s.dimension = 3;
    s.box_size = {1, 1, 1};
    s.coordinates = {{0.25, 0.5, 0.75}, {0.5, 0.5, 0.5}};
    s.velocities = {{1, 2, 3}, {4, 5, 6}};
    s.ids = {1, 2};
    for (const FieldDescriptor *f : fields::all)
        if (!is_vector_or_id(*f)) s.add(*f, {1.5, 2.5});
    io::write_snapshot_hdf5(file, s, {});
    hid_t h5 = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    ASSERT_GE(h5, 0);
    for (const FieldDescriptor *f : fields::all) {
        const std::string path = "/PartType0/" + std::string(f->hdf5_name);
        hid_t ds = H5Dopen2(h5, path.c_str(), H5P_DEFAULT);
        ASSERT_GE(ds, 0) << path;
        EXPECT_EQ(float_attr(ds, "U_M exponent"), f->units.mass) << path;
        EXPECT_EQ(float_attr(ds, "U_L exponent"), f->units.length) << path;
        EXPECT_EQ(float_attr(ds, "U_t exponent"), f->units.time) << path;
        EXPECT_EQ(string_attr(ds, "Description"), f->description) << path;
        EXPECT_EQ(string_attr(ds, "CsvName"),
                  is_vector_or_id(*f) ? std::string("<none>") : std::string(f->csv_name))
            << path;
        H5Dclose(ds);
        if (!f->yt_alias.empty()) {
            const std::string alias = "/PartType0/" + std::string(f->yt_alias);
            H5L_info_t link;
            ASSERT_GE(H5Lget_info(h5, alias.c_str(), &link, H5P_DEFAULT), 0) << alias;
            EXPECT_EQ(link.type, H5L_TYPE_SOFT) << alias;
        }
    }
    H5Fclose(h5);
    // And back: every field under its descriptor, with its values.
    const Snapshot r = io::read_snapshot_hdf5(file);
    ASSERT_EQ(r.fields.size(), s.fields.size());
    for (const auto &f : s.fields) {
        ASSERT_NE(r.find(f), nullptr) << f.hdf5_name;
        EXPECT_EQ(*r.find(f), f.values) << f.hdf5_name;
    }
    std::filesystem::remove(file);
}
