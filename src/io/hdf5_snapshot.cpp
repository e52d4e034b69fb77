#include "particula/io/hdf5_snapshot.hpp"

#include <algorithm>
#include <array>
#include <string_view>
#include <vector>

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

/// The dataset `field` of `rows` x `cols` values, with its description, its CSV name (scalars
/// only) and its dimensions in SWIFT's unit-exponent attributes.
template <class T>
void dataset(hid_t grp, const FieldDescriptor &field, const T *data, hsize_t rows, hsize_t cols,
             const UnitSystem &units, const std::string &file) {
    const std::string name(field.hdf5_name);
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
    attr_string(ds, "Description", std::string(field.description), file);
    if (cols == 1 && !field.csv_name.empty())
        attr_string(ds, "CsvName", std::string(field.csv_name), file);
    attr1(ds, "U_M exponent", field.units.mass, file);
    attr1(ds, "U_L exponent", field.units.length, file);
    attr1(ds, "U_t exponent", field.units.time, file);
    attr1(ds, "U_I exponent", 0.0f, file);
    attr1(ds, "U_T exponent", 0.0f, file);
    attr1(ds, "a-scale exponent", 0.0f, file);
    attr1(ds, "h-scale exponent", 0.0f, file);
    // As SWIFT writes them (no cosmology here, so the two factors are equal).
    const double factor = units.cgs_factor(field.units);
    attr1(ds, "Conversion factor to CGS (not including cosmological corrections)", factor, file);
    attr1(ds, "Conversion factor to physical CGS (including cosmological corrections)", factor,
          file);
    attr_string(ds, "Expression for physical CGS units", units.cgs_expression(field.units), file);
}

/// SWIFT's five units in cgs (exactly these five: swiftsimio reads every attribute of /Units).
void write_units(hid_t grp, const UnitSystem &u, const std::string &file) {
    attr1(grp, "Unit mass in cgs (U_M)", u.mass_cgs, file);
    attr1(grp, "Unit length in cgs (U_L)", u.length_cgs, file);
    attr1(grp, "Unit time in cgs (U_t)", u.time_cgs, file);
    attr1(grp, "Unit current in cgs (U_I)", 1.0, file);
    attr1(grp, "Unit temperature in cgs (U_T)", 1.0, file);
}

void write_header(hid_t h5, const Snapshot &s, const SnapshotInfo &info, const std::string &file) {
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
    counts[0] = static_cast<std::int64_t>(s.size());
    const std::array<std::int64_t, 7> zeros{};
    const std::array<double, 7> masses{};
    attr_array(header, "NumPart_ThisFile", counts.data(), 7, file);
    attr_array(header, "NumPart_Total", counts.data(), 7, file);
    attr_array(header, "NumPart_Total_HighWord", zeros.data(), 7, file);
    attr_array(header, "MassTable", masses.data(), 7, file);
    attr1(header, "NumFilesPerSnapshot", 1, file);
    attr1(header, "ThisFile", 0, file);
    attr1(header, "Flag_Entropy_ICs", 0, file);
    attr1(header, "Step", static_cast<std::int64_t>(s.step), file);
    attr_array(header, "BoxOrigin", s.box_lo.data(), 3, file);
    // "dimensionless" (the /Units factors are then 1 by convention, not cm, g, s) or "m kg s".
    attr_string(header, "UnitSystem", info.units.describe(), file);
}

/// The groups SWIFT's readers expect beside Header and PartType0, and the program's identity.
void write_metadata(hid_t h5, const Snapshot &s, const SnapshotInfo &info,
                    const std::string &file) {
    {
        Handle code = group(h5, "Code", file);
        attr_string(code, "Program", "particula", file);
        attr_string(code, "Version", info.version, file);
        attr_string(code, "Git Revision", info.git_revision, file);
        attr_string(code, "Compiler", info.compiler, file);
    }
    {
        Handle u = group(h5, "Units", file);
        write_units(u, info.units, file);
        Handle ic = group(h5, "InternalCodeUnits", file);
        write_units(ic, info.units, file);
    }
    {
        Handle rp = group(h5, "RuntimePars", file);
        const int periodic = s.periodic[0] || s.periodic[1] || s.periodic[2];
        attr1(rp, "PeriodicBoundariesOn", periodic, file);
        std::array<int, 3> periodic_axes{int(s.periodic[0]), int(s.periodic[1]),
                                         int(s.periodic[2])};
        attr_array(rp, "PeriodicAxes", periodic_axes.data(), 3, file);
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
}

void write_particles(hid_t h5, const Snapshot &s, const UnitSystem &units,
                     const std::string &file) {
    const auto n = static_cast<hsize_t>(s.size());
    Handle part = group(h5, "PartType0", file);
    // SWIFT's box is [0, BoxSize): positions are stored relative to Header/BoxOrigin, which
    // yt and swiftsimio then place correctly; read_snapshot_hdf5 adds the origin back.
    std::vector<std::array<Real, 3>> shifted(s.coordinates);
    for (auto &c : shifted)
        for (std::size_t a = 0; a < 3; ++a) c[a] -= s.box_lo[a];
    dataset(part, fields::coordinates, shifted.empty() ? nullptr : shifted[0].data(), n, 3, units,
            file);
    if (!s.velocities.empty())
        dataset(part, fields::velocities, s.velocities[0].data(), n, 3, units, file);
    dataset(part, fields::particle_ids, s.ids.data(), n, 1, units, file);
    for (const auto &f : s.fields) dataset(part, f, f.values.data(), n, 1, units, file);
    // Singular aliases for yt 4.1's SPH field table.
    for (const auto &f : s.fields)
        if (!f.yt_alias.empty()) {
            const std::string target(f.hdf5_name), link(f.yt_alias);
            check(H5Lcreate_soft(target.c_str(), part, link.c_str(), H5P_DEFAULT, H5P_DEFAULT),
                  file + ": cannot create link " + link);
        }
}

/// The bytes of the snapshot file, made in memory (HDF5's core driver, no backing store): the
/// library never writes to the disk itself, so a full disk or an unwritable directory is met
/// by the plain write of these bytes, and leaves no half-closed file in the library (which
/// HDF5 tried to close again at exit, and crashed).
std::vector<char> file_image(const std::string &file, const Snapshot &s, const SnapshotInfo &info) {
    if (s.ids.size() != s.size() || (!s.velocities.empty() && s.velocities.size() != s.size()))
        throw IoError(file + ": snapshot columns have different lengths");
    for (const auto &f : s.fields)
        if (f.values.size() != s.size())
            throw IoError(fmt::format("{}: field {} has {} values for {} particles", file,
                                      f.hdf5_name, f.values.size(), s.size()));

    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, file + ": file access property list");
    check(H5Pset_fapl_core(fapl, std::size_t(1) << 20, 0), file + ": in-memory file");
    Handle h5(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose,
              file + ": cannot create the file");
    write_header(h5, s, info, file);
    write_metadata(h5, s, info, file);
    write_particles(h5, s, info.units, file);
    check(H5Fflush(h5, H5F_SCOPE_GLOBAL), file + ": flush failed");
    const ssize_t size = H5Fget_file_image(h5, nullptr, 0);
    if (size <= 0) throw IoError(file + ": cannot take the file image");
    std::vector<char> image(static_cast<std::size_t>(size));
    if (H5Fget_file_image(h5, image.data(), image.size()) != size)
        throw IoError(file + ": cannot take the file image");
    return image;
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

Snapshot read_header(hid_t h5, const std::string &file) {
    Snapshot s;
    Handle header(H5Gopen2(h5, "Header", H5P_DEFAULT), H5Gclose, file + ": /Header");
    s.time = read_attr_array<double>(header, "Time", file).at(0);
    s.dimension = read_attr_array<int>(header, "Dimension", file).at(0);
    const auto box = read_attr_array<double>(header, "BoxSize", file);
    if (box.size() != 3) throw IoError(file + ": BoxSize must have 3 components");
    std::copy(box.begin(), box.end(), s.box_size.begin());
    if (H5Aexists(header, "BoxOrigin") > 0) {
        const auto lo = read_attr_array<double>(header, "BoxOrigin", file);
        if (lo.size() != 3) throw IoError(file + ": BoxOrigin must have 3 components");
        std::copy(lo.begin(), lo.end(), s.box_lo.begin());
    }
    if (H5Aexists(header, "Step") > 0)
        s.step =
            static_cast<std::size_t>(read_attr_array<std::int64_t>(header, "Step", file).at(0));
    return s;
}

/// Read dataset `name` of group `part`, which must hold `expect` values, as `type` into `out`.
void read_dataset(hid_t part, const std::string &name, hid_t type, void *out, hsize_t expect,
                  const std::string &file) {
    Handle ds(H5Dopen2(part, name.c_str(), H5P_DEFAULT), H5Dclose, file + ": " + name);
    Handle space(H5Dget_space(ds), H5Sclose, file + ": dataspace");
    if (static_cast<hsize_t>(H5Sget_simple_extent_npoints(space)) != expect)
        throw IoError(fmt::format("{}: dataset {} has the wrong size", file, name));
    if (expect > 0)
        check(H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out),
              fmt::format("{}: cannot read {} (checksum or format error)", file, name));
}

/// The names of the datasets of `group`, in name order, without its soft links (aliases).
std::vector<std::string> dataset_names(hid_t group, const std::string &file) {
    H5G_info_t info;
    check(H5Gget_info(group, &info), file + ": /PartType0");
    std::vector<std::string> names;
    for (hsize_t i = 0; i < info.nlinks; ++i) {
        H5L_info_t link;
        check(H5Lget_info_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, &link, H5P_DEFAULT),
              file + ": /PartType0 link");
        if (link.type != H5L_TYPE_HARD) continue;
        const ssize_t length =
            H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
        if (length < 0) throw IoError(file + ": /PartType0 link name");
        std::vector<char> name(static_cast<std::size_t>(length) + 1, '\0');
        H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(),
                           H5P_DEFAULT);
        names.emplace_back(name.data());
    }
    return names;
}

/// Coordinates (back in the case's frame), IDs, velocities and every scalar field.
void read_particles(hid_t part, const std::string &file, Snapshot &s) {
    Handle coords(H5Dopen2(part, "Coordinates", H5P_DEFAULT), H5Dclose,
                  file + ": PartType0/Coordinates is missing");
    Handle cspace(H5Dget_space(coords), H5Sclose, file + ": dataspace");
    hsize_t dims[2] = {0, 0};
    if (H5Sget_simple_extent_ndims(cspace) != 2)
        throw IoError(file + ": Coordinates must be N x 3");
    H5Sget_simple_extent_dims(cspace, dims, nullptr);
    const hsize_t n = dims[0];
    s.coordinates.resize(n);
    read_dataset(part, "Coordinates", H5T_NATIVE_DOUBLE, s.coordinates.data(), n * 3, file);
    for (auto &c : s.coordinates)
        for (std::size_t a = 0; a < 3; ++a) c[a] += s.box_lo[a];
    s.ids.resize(n);
    read_dataset(part, "ParticleIDs", H5T_NATIVE_UINT64, s.ids.data(), n, file);
    for (const std::string &name : dataset_names(part, file)) {
        if (name == fields::coordinates.hdf5_name || name == fields::particle_ids.hdf5_name)
            continue;
        if (name == fields::velocities.hdf5_name) {
            s.velocities.resize(n);
            read_dataset(part, name, H5T_NATIVE_DOUBLE, s.velocities.data(), n * 3, file);
            continue;
        }
        const FieldDescriptor *field = fields::find_hdf5(name);
        if (!field) throw IoError(fmt::format("{}: PartType0/{} is not a known field", file, name));
        std::vector<Real> values(n);
        read_dataset(part, name, H5T_NATIVE_DOUBLE, values.data(), n, file);
        s.add(*field, std::move(values));
    }
}

} // namespace

void write_snapshot_hdf5(const std::filesystem::path &file, const Snapshot &s,
                         const SnapshotInfo &info) {
    std::vector<char> image;
    {
        QuietErrors quiet;
        image = file_image(file.string(), s, info);
    }
    write_text_atomically(file, std::string_view(image.data(), image.size()));
}

Snapshot read_snapshot_hdf5(const std::filesystem::path &path) {
    QuietErrors quiet;
    const std::string file = path.string();
    if (!std::filesystem::exists(path)) throw IoError(file + ": no such file");
    Handle h5(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose,
              file + ": not an HDF5 file (or unreadable)");
    if (H5Lexists(h5, "Header", H5P_DEFAULT) <= 0 || H5Lexists(h5, "PartType0", H5P_DEFAULT) <= 0)
        throw IoError(file + ": not a particula snapshot (no /Header or /PartType0)");
    Snapshot s = read_header(h5, file);
    Handle part(H5Gopen2(h5, "PartType0", H5P_DEFAULT), H5Gclose, file + ": /PartType0");
    read_particles(part, file, s);
    return s;
}

std::unique_ptr<SnapshotWriter> make_hdf5_writer(const std::filesystem::path &dir,
                                                 const SnapshotInfo &info) {
    return simple_writer([dir, info](std::size_t index, const Snapshot &s) {
        write_snapshot_hdf5(dir / (snapshot_stem(index) + ".h5"), s, info);
    });
}

} // namespace particula::io
