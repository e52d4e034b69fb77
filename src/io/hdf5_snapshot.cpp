#include "particula/io/hdf5_snapshot.hpp"

#include <algorithm>
#include <array>
#include <map>

#include <fmt/format.h>
#include <hdf5.h>

#include "particula/core/error.hpp"
#include "particula/io/atomic_file.hpp"

namespace particula::io {

namespace {

/// Closes an HDF5 handle when it goes out of scope.
class Handle {
public:
    Handle(hid_t id, herr_t (*close)(hid_t), const std::string &what) : m_id(id), m_close(close) {
        if (id < 0) throw IoError(what);
    }
    Handle(const Handle &) = delete;
    Handle &operator=(const Handle &) = delete;
    ~Handle() {
        if (m_id >= 0) m_close(m_id);
    }
    operator hid_t() const { return m_id; }

private:
    hid_t m_id;
    herr_t (*m_close)(hid_t);
};

void check(herr_t status, const std::string &what) {
    if (status < 0) throw IoError(what);
}

/// Silence HDF5's own error printing for the lifetime of the object: errors become IoError.
class QuietErrors {
public:
    QuietErrors() {
        H5Eget_auto2(H5E_DEFAULT, &m_func, &m_data);
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
    ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, m_func, m_data); }

private:
    H5E_auto2_t m_func = nullptr;
    void *m_data = nullptr;
};

Handle group(hid_t parent, const char *name, const std::string &file) {
    return Handle(H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                  fmt::format("{}: cannot create group {}", file, name));
}

template <class T>
hid_t native_type();
template <>
hid_t native_type<double>() {
    return H5T_NATIVE_DOUBLE;
}
template <>
hid_t native_type<float>() {
    return H5T_NATIVE_FLOAT;
}
template <>
hid_t native_type<std::int64_t>() {
    return H5T_NATIVE_INT64;
}
template <>
hid_t native_type<std::uint64_t>() {
    return H5T_NATIVE_UINT64;
}
template <>
hid_t native_type<int>() {
    return H5T_NATIVE_INT;
}

template <class T>
void attr_array(hid_t obj, const char *name, const T *values, hsize_t n, const std::string &file) {
    Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, file + ": dataspace");
    Handle attr(H5Acreate2(obj, name, native_type<T>(), space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                fmt::format("{}: cannot create attribute {}", file, name));
    check(H5Awrite(attr, native_type<T>(), values), file + ": cannot write attribute " + name);
}

template <class T>
void attr1(hid_t obj, const char *name, T value, const std::string &file) {
    attr_array(obj, name, &value, 1, file);
}

/// Fixed-length ASCII string attribute (yt decodes Header/Code as bytes).
void attr_string(hid_t obj, const char *name, const std::string &value, const std::string &file) {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose, file + ": string type");
    check(H5Tset_size(type, std::max<std::size_t>(value.size(), 1)), file + ": string size");
    check(H5Tset_strpad(type, H5T_STR_NULLPAD), file + ": string pad");
    Handle space(H5Screate(H5S_SCALAR), H5Sclose, file + ": dataspace");
    Handle attr(H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                fmt::format("{}: cannot create attribute {}", file, name));
    const std::string padded = value.empty() ? std::string(1, '\0') : value;
    check(H5Awrite(attr, type, padded.data()), file + ": cannot write attribute " + name);
}

/// SWIFT unit exponents (mass, length, time) of the fields we know.
std::array<float, 3> unit_exponents(const std::string &name) {
    static const std::map<std::string, std::array<float, 3>> table = {
        {"Coordinates", {0, 1, 0}},
        {"Velocities", {0, 1, -1}},
        {"Masses", {1, 0, 0}},
        {"Densities", {1, -3, 0}},
        {"InternalEnergies", {0, 2, -2}},
        {"Pressures", {1, -1, -2}},
        {"SmoothingLengths", {0, 1, 0}},
        {"Heights", {0, 1, 0}},
    };
    auto it = table.find(name);
    return it == table.end() ? std::array<float, 3>{0, 0, 0} : it->second;
}

template <class T>
void dataset(hid_t grp, const std::string &name, const T *data, hsize_t rows, hsize_t cols,
             const std::string &description, const std::string &csv_name, const std::string &file) {
    const int rank = cols > 1 ? 2 : 1;
    const hsize_t dims[2] = {rows, cols};
    Handle space(H5Screate_simple(rank, dims, nullptr), H5Sclose, file + ": dataspace");
    Handle plist(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, file + ": property list");
    if (rows > 0) {
        const hsize_t chunk[2] = {std::min<hsize_t>(rows, 1 << 16), cols};
        check(H5Pset_chunk(plist, rank, chunk), file + ": chunking");
        check(H5Pset_fletcher32(plist), file + ": checksum filter");
    }
    Handle ds(
        H5Dcreate2(grp, name.c_str(), native_type<T>(), space, H5P_DEFAULT, plist, H5P_DEFAULT),
        H5Dclose, fmt::format("{}: cannot create dataset {}", file, name));
    if (rows > 0)
        check(H5Dwrite(ds, native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
              fmt::format("{}: cannot write dataset {}", file, name));
    attr_string(ds, "Description", description, file);
    if (!csv_name.empty()) attr_string(ds, "CsvName", csv_name, file);
    const auto e = unit_exponents(name);
    attr1(ds, "U_M exponent", e[0], file);
    attr1(ds, "U_L exponent", e[1], file);
    attr1(ds, "U_t exponent", e[2], file);
    attr1(ds, "U_I exponent", 0.0f, file);
    attr1(ds, "U_T exponent", 0.0f, file);
    attr1(ds, "a-scale exponent", 0.0f, file);
    attr1(ds, "h-scale exponent", 0.0f, file);
}

void units(hid_t grp, const std::string &file) {
    for (const char *name :
         {"Unit mass in cgs (U_M)", "Unit length in cgs (U_L)", "Unit time in cgs (U_t)",
          "Unit current in cgs (U_I)", "Unit temperature in cgs (U_T)"})
        attr1(grp, name, 1.0, file);
}

void write_file(const std::filesystem::path &path, const std::string &file, const Snapshot &s,
                const SnapshotInfo &info) {
    const auto n = static_cast<hsize_t>(s.size());
    if (s.ids.size() != s.size() || (!s.velocities.empty() && s.velocities.size() != s.size()))
        throw IoError(file + ": snapshot columns have different lengths");
    for (const auto &f : s.fields)
        if (f.values.size() != s.size())
            throw IoError(fmt::format("{}: field {} has {} values for {} particles", file,
                                      f.hdf5_name, f.values.size(), s.size()));

    Handle h5(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
              file + ": cannot create the file");
    {
        Handle header = group(h5, "Header", file);
        attr_string(header, "Code", "SWIFT", file); // the layout yt's SWIFT frontend reads
        attr_string(header, "RunName", info.run_name, file);
        // Unused axes get a unit extent: readers (yt's particle index) need a non-empty box.
        std::array<double, 3> box = s.box_size;
        for (std::size_t a = 0; a < 3; ++a)
            if (int(a) >= s.dimension && !(box[a] > 0)) box[a] = 1.0;
        attr_array(header, "BoxSize", box.data(), 3, file);
        attr1(header, "Dimension", s.dimension, file);
        attr1(header, "Time", s.time, file);
        attr1(header, "Redshift", 0.0, file);
        attr1(header, "Scale-factor", 1.0, file);
        std::array<std::int64_t, 7> counts{};
        counts[0] = static_cast<std::int64_t>(n);
        const std::array<std::int64_t, 7> zeros{};
        const std::array<double, 7> masses{};
        attr_array(header, "NumPart_ThisFile", counts.data(), 7, file);
        attr_array(header, "NumPart_Total", counts.data(), 7, file);
        attr_array(header, "NumPart_Total_HighWord", zeros.data(), 7, file);
        attr_array(header, "MassTable", masses.data(), 7, file);
        attr1(header, "NumFilesPerSnapshot", 1, file);
        attr1(header, "ThisFile", 0, file);
        attr1(header, "Flag_Entropy_ICs", 0, file);
        attr1(header, "Step", info.step, file);
        attr_array(header, "BoxOrigin", s.box_lo.data(), 3, file);
    }
    {
        Handle code = group(h5, "Code", file);
        attr_string(code, "Program", "particula", file);
        attr_string(code, "Version", info.version, file);
        attr_string(code, "Git Revision", info.git_revision, file);
        attr_string(code, "Compiler", info.compiler, file);
    }
    {
        Handle u = group(h5, "Units", file);
        units(u, file);
        Handle ic = group(h5, "InternalCodeUnits", file);
        units(ic, file);
    }
    {
        Handle rp = group(h5, "RuntimePars", file);
        const int periodic = s.periodic[0] || s.periodic[1] || s.periodic[2];
        attr1(rp, "PeriodicBoundariesOn", periodic, file);
        std::array<int, 3> axes{int(s.periodic[0]), int(s.periodic[1]), int(s.periodic[2])};
        attr_array(rp, "PeriodicAxes", axes.data(), 3, file);
    }
    {
        Handle policy = group(h5, "Policy", file);
        attr1(policy, "cosmological integration", 0, file);
    }
    {
        Handle params = group(h5, "Parameters", file);
        attr_string(params, "case.toml", info.resolved_case, file);
    }
    {
        Handle hydro = group(h5, "HydroScheme", file);
        attr_string(hydro, "Scheme", info.method, file);
        attr1(hydro, "Dimension", s.dimension, file);
        for (const auto &[k, v] : s.scheme) attr_string(hydro, k.c_str(), v, file);
    }
    { Handle sub = group(h5, "SubgridScheme", file); }
    {
        Handle cosmo = group(h5, "Cosmology", file);
        attr1(cosmo, "Cosmological run", 0, file);
    }
    {
        Handle part = group(h5, "PartType0", file);
        // SWIFT's box is [0, BoxSize): positions are stored relative to Header/BoxOrigin, which
        // yt and swiftsimio then place correctly; read_snapshot_hdf5 adds the origin back.
        std::vector<std::array<Real, 3>> shifted(s.coordinates);
        for (auto &c : shifted)
            for (std::size_t a = 0; a < 3; ++a) c[a] -= s.box_lo[a];
        dataset(part, "Coordinates", shifted.empty() ? nullptr : shifted[0].data(), n, 3,
                "Positions of the particles relative to Header/BoxOrigin", "", file);
        if (!s.velocities.empty())
            dataset(part, "Velocities", s.velocities[0].data(), n, 3, "Velocities of the particles",
                    "", file);
        dataset(part, "ParticleIDs", s.ids.data(), n, 1, "Unique IDs of the particles", "", file);
        for (const auto &f : s.fields)
            dataset(part, f.hdf5_name, f.values.data(), n, 1, f.description, f.csv_name, file);
        // Singular aliases for yt 4.1's SPH field table.
        const std::pair<const char *, const char *> links[] = {
            {"SmoothingLengths", "SmoothingLength"},
            {"InternalEnergies", "InternalEnergy"},
            {"Densities", "Density"}};
        for (const auto &[target, alias] : links)
            if (std::any_of(s.fields.begin(), s.fields.end(),
                            [&](const FieldColumn &f) { return f.hdf5_name == target; }))
                check(H5Lcreate_soft(target, part, alias, H5P_DEFAULT, H5P_DEFAULT),
                      file + ": cannot create link " + alias);
    }
    check(H5Fflush(h5, H5F_SCOPE_GLOBAL), file + ": flush failed");
}

std::string read_string_attr(hid_t obj, const char *name) {
    if (H5Aexists(obj, name) <= 0) return {};
    Handle attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose, "attribute");
    Handle type(H5Aget_type(attr), H5Tclose, "attribute type");
    if (H5Tis_variable_str(type) > 0) return {};
    const std::size_t size = H5Tget_size(type);
    std::string value(size + 1, '\0');
    Handle mem(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
    H5Tset_size(mem, size + 1);
    check(H5Aread(attr, mem, value.data()), "attribute read");
    value.erase(std::find(value.begin(), value.end(), '\0'), value.end());
    return value;
}

template <class T>
std::vector<T> read_attr_array(hid_t obj, const char *name, const std::string &file) {
    if (H5Aexists(obj, name) <= 0)
        throw IoError(fmt::format("{}: attribute {} is missing", file, name));
    Handle attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose, file + ": attribute");
    Handle space(H5Aget_space(attr), H5Sclose, file + ": dataspace");
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    std::vector<T> out(static_cast<std::size_t>(std::max<hssize_t>(n, 0)));
    check(H5Aread(attr, native_type<T>(), out.data()),
          fmt::format("{}: cannot read {}", file, name));
    return out;
}

} // namespace

void write_snapshot_hdf5(const std::filesystem::path &file, const Snapshot &s,
                         const SnapshotInfo &info) {
    QuietErrors quiet;
    write_atomically(
        file, [&](const std::filesystem::path &tmp) { write_file(tmp, file.string(), s, info); });
}

Snapshot read_snapshot_hdf5(const std::filesystem::path &path) {
    QuietErrors quiet;
    const std::string file = path.string();
    if (!std::filesystem::exists(path)) throw IoError(file + ": no such file");
    Handle h5(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose,
              file + ": not an HDF5 file (or unreadable)");
    if (H5Lexists(h5, "Header", H5P_DEFAULT) <= 0 || H5Lexists(h5, "PartType0", H5P_DEFAULT) <= 0)
        throw IoError(file + ": not a particula snapshot (no /Header or /PartType0)");
    Snapshot s;
    {
        Handle header(H5Gopen2(h5, "Header", H5P_DEFAULT), H5Gclose, file + ": /Header");
        s.time = read_attr_array<double>(header, "Time", file).at(0);
        s.dimension = read_attr_array<int>(header, "Dimension", file).at(0);
        const auto box = read_attr_array<double>(header, "BoxSize", file);
        if (box.size() != 3) throw IoError(file + ": BoxSize must have 3 components");
        std::copy(box.begin(), box.end(), s.box_size.begin());
        if (H5Aexists(header, "BoxOrigin") > 0) {
            const auto lo = read_attr_array<double>(header, "BoxOrigin", file);
            std::copy(lo.begin(), lo.begin() + 3, s.box_lo.begin());
        }
    }
    Handle part(H5Gopen2(h5, "PartType0", H5P_DEFAULT), H5Gclose, file + ": /PartType0");
    hsize_t count = 0;
    check(H5Gget_num_objs(part, &count), file + ": /PartType0");
    auto read_dataset = [&](const std::string &name, hid_t type, void *out, hsize_t expect) {
        Handle ds(H5Dopen2(part, name.c_str(), H5P_DEFAULT), H5Dclose, file + ": " + name);
        Handle space(H5Dget_space(ds), H5Sclose, file + ": dataspace");
        if (static_cast<hsize_t>(H5Sget_simple_extent_npoints(space)) != expect)
            throw IoError(fmt::format("{}: dataset {} has the wrong size", file, name));
        if (expect > 0)
            check(H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out),
                  fmt::format("{}: cannot read {} (checksum or format error)", file, name));
    };
    Handle coords(H5Dopen2(part, "Coordinates", H5P_DEFAULT), H5Dclose,
                  file + ": PartType0/Coordinates is missing");
    Handle cspace(H5Dget_space(coords), H5Sclose, file + ": dataspace");
    hsize_t dims[2] = {0, 0};
    if (H5Sget_simple_extent_ndims(cspace) != 2)
        throw IoError(file + ": Coordinates must be N x 3");
    H5Sget_simple_extent_dims(cspace, dims, nullptr);
    const hsize_t n = dims[0];
    s.coordinates.resize(n);
    read_dataset("Coordinates", H5T_NATIVE_DOUBLE, s.coordinates.data(), n * 3);
    for (auto &c : s.coordinates)
        for (std::size_t a = 0; a < 3; ++a) c[a] += s.box_lo[a];
    s.ids.resize(n);
    read_dataset("ParticleIDs", H5T_NATIVE_UINT64, s.ids.data(), n);
    for (hsize_t i = 0; i < count; ++i) {
        char name[256];
        H5Gget_objname_by_idx(part, i, name, sizeof name);
        H5L_info_t linfo;
        if (H5Lget_info(part, name, &linfo, H5P_DEFAULT) < 0 || linfo.type != H5L_TYPE_HARD)
            continue; // aliases
        const std::string nm = name;
        if (nm == "Coordinates" || nm == "ParticleIDs") continue;
        if (nm == "Velocities") {
            s.velocities.resize(n);
            read_dataset(nm, H5T_NATIVE_DOUBLE, s.velocities.data(), n * 3);
            continue;
        }
        FieldColumn f;
        f.hdf5_name = nm;
        f.values.resize(n);
        read_dataset(nm, H5T_NATIVE_DOUBLE, f.values.data(), n);
        Handle ds(H5Dopen2(part, name, H5P_DEFAULT), H5Dclose, file + ": " + nm);
        f.csv_name = read_string_attr(ds, "CsvName");
        f.description = read_string_attr(ds, "Description");
        s.fields.push_back(std::move(f));
    }
    return s;
}

} // namespace particula::io
