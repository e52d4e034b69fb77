// SPH initial data from a snapshot in the SWIFT layout: particula's own snapshots, or SWIFT's
// initial-condition files (Springel 2005, "The cosmological simulation code GADGET-2", whose
// layout SWIFT keeps: /Header with BoxSize, /Units, and /PartType0 with Coordinates (N x 3),
// Velocities, Masses, InternalEnergy, SmoothingLength and ParticleIDs).  Particles are taken in
// the order of their IDs and numbered 1..N again, so that a run started from its own t = 0
// snapshot starts from the same particles in the same order.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <numeric>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <hdf5.h>

#include "initial_sources.hpp"
#include "particula/io/memory.hpp"
#include "particula/io/units.hpp"

namespace particula::sph {

namespace {

/// An open HDF5 object, closed when it goes out of scope.
class Object {
public:
    Object(hid_t id, herr_t (*close)(hid_t)) : m_id(id), m_close(close) {}
    Object(const Object &) = delete;
    Object &operator=(const Object &) = delete;
    ~Object() {
        if (m_id >= 0) m_close(m_id);
    }
    bool valid() const { return m_id >= 0; }
    hid_t id() const { return m_id; }

private:
    hid_t m_id;
    herr_t (*m_close)(hid_t);
};

/// HDF5's own error printing is off while a file is read: our messages name the problem.
class SilentErrors {
public:
    SilentErrors() {
        H5Eget_auto2(H5E_DEFAULT, &m_func, &m_data);
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
    SilentErrors(const SilentErrors &) = delete;
    SilentErrors &operator=(const SilentErrors &) = delete;
    ~SilentErrors() { H5Eset_auto2(H5E_DEFAULT, m_func, m_data); }

private:
    H5E_auto2_t m_func = nullptr;
    void *m_data = nullptr;
};

/// What the file holds, in its own units; vectors have 3 components per particle.
struct FileParticles {
    int dimension = 3;
    std::array<Real, 3> lo{0, 0, 0}, size{0, 0, 0};
    std::optional<std::array<bool, 3>> periodic; ///< RuntimePars/PeriodicAxes, if recorded
    std::size_t n = 0;
    std::vector<Real> x, v, m, u, h;
    std::vector<ParticleId> ids;
    bool physical = false;              ///< the file declares physical units (a /Units group, not
                                        ///< Header/UnitSystem = "dimensionless")
    std::array<double, 3> cgs{1, 1, 1}; ///< its length, mass and time units in cm, g, s
};

/// Reads one file, failing on initial.file with the file's name and what is wrong.
class Reader {
public:
    Reader(const io::KeyReader &in, std::string path) : m_in(in), m_path(std::move(path)) {}

    [[noreturn]] void fail(const std::string &what) const {
        m_in.fail("initial.file", fmt::format("{}: {}", m_path, what));
    }

    FileParticles read(int dimension) {
        std::error_code ec;
        if (m_path.empty() || !std::filesystem::is_regular_file(m_path, ec)) fail("no such file");
        SilentErrors quiet;
        m_file.emplace(H5Fopen(m_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
        if (!m_file->valid()) fail("cannot open it as an HDF5 file");
        for (const char *g : {"Header", "PartType0"})
            if (H5Lexists(m_file->id(), g, H5P_DEFAULT) <= 0)
                fail(fmt::format("no /{} group (not a snapshot in the SWIFT layout)", g));
        FileParticles f;
        header(f, dimension);
        units(f);
        particles(f, dimension);
        return f;
    }

private:
    bool has_attribute(hid_t obj, const char *name) const { return H5Aexists(obj, name) > 0; }

    std::vector<double> reals_attribute(hid_t obj, const char *group, const char *name) const {
        Object attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
        Object space(attr.valid() ? H5Aget_space(attr.id()) : -1, H5Sclose);
        if (!space.valid()) fail(fmt::format("cannot open attribute {}/{}", group, name));
        std::vector<double> out(
            std::size_t(std::max<hssize_t>(H5Sget_simple_extent_npoints(space.id()), 0)));
        if (out.empty() || H5Aread(attr.id(), H5T_NATIVE_DOUBLE, out.data()) < 0)
            fail(fmt::format("cannot read attribute {}/{} as numbers", group, name));
        return out;
    }

    std::string string_attribute(hid_t obj, const char *name) const {
        Object attr(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
        Object type(attr.valid() ? H5Aget_type(attr.id()) : -1, H5Tclose);
        if (!type.valid() || H5Tget_class(type.id()) != H5T_STRING || H5Tis_variable_str(type.id()))
            return {};
        std::string text(H5Tget_size(type.id()), '\0');
        if (H5Aread(attr.id(), type.id(), text.data()) < 0) return {};
        return text.substr(0, text.find('\0'));
    }

    void header(FileParticles &f, int dimension) {
        Object header(H5Gopen2(m_file->id(), "Header", H5P_DEFAULT), H5Gclose);
        if (!header.valid()) fail("cannot open /Header");
        if (has_attribute(header.id(), "Dimension"))
            f.dimension = int(reals_attribute(header.id(), "Header", "Dimension").front());
        if (f.dimension != dimension)
            m_in.fail("domain.dimension",
                      fmt::format("is {} but initial.file {} holds {}D particles (Header/"
                                  "Dimension{}): set domain.dimension = {}",
                                  dimension, m_path, f.dimension,
                                  has_attribute(header.id(), "Dimension") ? "" : " absent: 3D",
                                  f.dimension));
        if (!has_attribute(header.id(), "BoxSize")) fail("no Header/BoxSize");
        const auto box = reals_attribute(header.id(), "Header", "BoxSize");
        if (box.size() != 1 && box.size() != 3) fail("Header/BoxSize must hold 1 or 3 values");
        for (std::size_t a = 0; a < 3; ++a) f.size[a] = box.size() == 1 ? box[0] : box[a];
        for (int a = 0; a < dimension; ++a)
            if (!(f.size[std::size_t(a)] > 0) || !std::isfinite(f.size[std::size_t(a)]))
                fail(fmt::format("Header/BoxSize[{}] = {} (must be finite and > 0)", a,
                                 f.size[std::size_t(a)]));
        if (has_attribute(header.id(), "BoxOrigin")) {
            const auto lo = reals_attribute(header.id(), "Header", "BoxOrigin");
            if (lo.size() != 3) fail("Header/BoxOrigin must hold 3 values");
            std::copy(lo.begin(), lo.end(), f.lo.begin());
        }
        if (has_attribute(header.id(), "Flag_Entropy_ICs") &&
            reals_attribute(header.id(), "Header", "Flag_Entropy_ICs").front() != 0)
            fail("Header/Flag_Entropy_ICs is set: entropies instead of internal energies are "
                 "not supported");
        f.physical = string_attribute(header.id(), "UnitSystem") != "dimensionless";
        if (H5Lexists(m_file->id(), "RuntimePars", H5P_DEFAULT) > 0) {
            Object rp(H5Gopen2(m_file->id(), "RuntimePars", H5P_DEFAULT), H5Gclose);
            if (rp.valid() && has_attribute(rp.id(), "PeriodicAxes")) {
                const auto axes = reals_attribute(rp.id(), "RuntimePars", "PeriodicAxes");
                if (axes.size() == 3) f.periodic = {{axes[0] != 0, axes[1] != 0, axes[2] != 0}};
            }
        }
        m_mass_table = has_attribute(header.id(), "MassTable")
                           ? reals_attribute(header.id(), "Header", "MassTable").front()
                           : 0;
    }

    void units(FileParticles &f) const {
        if (H5Lexists(m_file->id(), "Units", H5P_DEFAULT) <= 0) {
            f.physical = false;
            return;
        }
        Object u(H5Gopen2(m_file->id(), "Units", H5P_DEFAULT), H5Gclose);
        if (!u.valid()) fail("cannot open /Units");
        const char *names[3] = {"Unit length in cgs (U_L)", "Unit mass in cgs (U_M)",
                                "Unit time in cgs (U_t)"};
        for (std::size_t k = 0; k < 3; ++k) {
            if (!has_attribute(u.id(), names[k])) fail(fmt::format("no Units/{}", names[k]));
            f.cgs[k] = reals_attribute(u.id(), "Units", names[k]).front();
            if (!(f.cgs[k] > 0) || !std::isfinite(f.cgs[k]))
                fail(fmt::format("Units/{} = {} (must be finite and > 0)", names[k], f.cgs[k]));
        }
    }

    /// The first of `names` present in /PartType0, or nullptr.
    const char *find(hid_t part, std::initializer_list<const char *> names) const {
        for (const char *name : names)
            if (H5Lexists(part, name, H5P_DEFAULT) > 0) return name;
        return nullptr;
    }

    /// Dataset `name` of `rows` particles as doubles; vectors (`vector`) have 3 columns in the
    /// result, from a dataset of 3 or `dimension` columns (missing ones 0).
    std::vector<Real> column(hid_t part, const char *name, bool vector, int dimension,
                             std::size_t &rows) const {
        Object ds(H5Dopen2(part, name, H5P_DEFAULT), H5Dclose);
        Object space(ds.valid() ? H5Dget_space(ds.id()) : -1, H5Sclose);
        if (!space.valid()) fail(fmt::format("cannot open PartType0/{}", name));
        const int rank = H5Sget_simple_extent_ndims(space.id());
        std::array<hsize_t, 2> dims{0, 1};
        if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr) < 0)
            fail(fmt::format("PartType0/{} must be a table of one row per particle", name));
        const std::size_t cols = rank == 2 ? std::size_t(dims[1]) : 1;
        const bool ok = vector ? (cols == 3 || cols == std::size_t(dimension)) : cols == 1;
        if (!ok)
            fail(fmt::format("PartType0/{} has {} columns (expected {})", name, cols,
                             vector ? fmt::format("3 or {}", dimension) : std::string("1")));
        if (rows == 0) {
            rows = std::size_t(dims[0]);
            if (rows == 0) fail("PartType0 holds no particles");
            io::check_memory("sph: the particles of initial.file", double(rows), 2048,
                             "give a file with fewer particles");
        } else if (std::size_t(dims[0]) != rows) {
            fail(fmt::format("PartType0/{} has {} rows for {} particles", name, dims[0], rows));
        }
        std::vector<Real> raw(rows * cols);
        if (H5Dread(ds.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()) < 0)
            fail(fmt::format("cannot read PartType0/{} (not numbers, or damaged)", name));
        if (!vector || cols == 3) return raw;
        std::vector<Real> out(rows * 3, 0);
        for (std::size_t i = 0; i < rows; ++i)
            for (std::size_t a = 0; a < cols; ++a) out[3 * i + a] = raw[cols * i + a];
        return out;
    }

    void particles(FileParticles &f, int dimension) const {
        Object part(H5Gopen2(m_file->id(), "PartType0", H5P_DEFAULT), H5Gclose);
        if (!part.valid()) fail("cannot open /PartType0");
        const hid_t p = part.id();
        if (!find(p, {"Coordinates"})) fail("no PartType0/Coordinates");
        f.x = column(p, "Coordinates", true, dimension, f.n);
        if (find(p, {"Velocities"}))
            f.v = column(p, "Velocities", true, dimension, f.n);
        else
            f.v.assign(3 * f.n, 0);
        if (find(p, {"Masses"}))
            f.m = column(p, "Masses", false, dimension, f.n);
        else if (m_mass_table > 0)
            f.m.assign(f.n, m_mass_table);
        else
            fail("no PartType0/Masses (and no Header/MassTable)");
        if (const char *u = find(p, {"InternalEnergy", "InternalEnergies"}))
            f.u = column(p, u, false, dimension, f.n);
        if (const char *h = find(p, {"SmoothingLength", "SmoothingLengths"}))
            f.h = column(p, h, false, dimension, f.n);
        if (find(p, {"ParticleIDs"})) {
            Object ds(H5Dopen2(p, "ParticleIDs", H5P_DEFAULT), H5Dclose);
            Object space(ds.valid() ? H5Dget_space(ds.id()) : -1, H5Sclose);
            if (!space.valid() || std::size_t(H5Sget_simple_extent_npoints(space.id())) != f.n)
                fail("PartType0/ParticleIDs must hold one ID per particle");
            f.ids.resize(f.n);
            if (H5Dread(ds.id(), H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, f.ids.data()) <
                0)
                fail("cannot read PartType0/ParticleIDs as integers");
        }
    }

    const io::KeyReader &m_in;
    std::string m_path;
    std::optional<Object> m_file;
    Real m_mass_table = 0; ///< Header/MassTable[0]: the mass where PartType0/Masses is absent
};

/// The factors from the file's units to the case's: length, mass, time.
std::array<double, 3> conversion(io::KeyReader &in, const FileParticles &f) {
    const io::UnitSystem u = io::make_unit_system(in.choice("units.length"),
                                                  in.choice("units.mass"), in.choice("units.time"));
    if (u.dimensionless() || !f.physical) return {1, 1, 1};
    return {f.cgs[0] / u.length_cgs, f.cgs[1] / u.mass_cgs, f.cgs[2] / u.time_cgs};
}

} // namespace

template <int D>
InitialData<D> file_initial(io::KeyReader &in, Boundary kind, const Settings &s) {
    const std::string path = in.string("initial.file");
    Reader reader(in, path);
    FileParticles f = reader.read(D);
    const auto [fl, fm, ft] = conversion(in, f);
    const Real fv = fl / ft;

    InitialData<D> ic;
    Vec<D> lo, hi;
    std::array<bool, D> periodic{};
    for (int a = 0; a < D; ++a) {
        const auto k = std::size_t(a);
        lo[a] = f.lo[k] * fl;
        hi[a] = lo[a] + f.size[k] * fl;
        periodic[k] = f.periodic ? (*f.periodic)[k] || kind == Boundary::periodic
                                 : kind == Boundary::periodic;
        ic.boundary[k] = periodic[k] ? Boundary::periodic : kind;
    }
    ic.box = Box<D>(lo, hi, periodic);
    // By ID (the order of a run's initial data), the file's order where IDs are absent.
    std::vector<std::size_t> order(f.n);
    std::iota(order.begin(), order.end(), std::size_t(0));
    const std::vector<ParticleId> &ids = f.ids;
    if (!ids.empty())
        std::stable_sort(order.begin(), order.end(),
                         [&ids](std::size_t a, std::size_t b) { return ids[a] < ids[b]; });
    const bool ideal = s.eos == Eos::ideal;
    if (ideal && f.u.empty()) reader.fail("no PartType0/InternalEnergy (an ideal gas needs it)");
    const Real h_guess = s.eta * std::pow(ic.box.volume() / Real(f.n), Real(1) / Real(D));
    for (std::size_t i : order) {
        Vec<D> x, v;
        for (int a = 0; a < D; ++a) {
            // Stored relative to Header/BoxOrigin (0 in SWIFT's files).
            x[a] = (f.x[3 * i + std::size_t(a)] + f.lo[std::size_t(a)]) * fl;
            v[a] = f.v[3 * i + std::size_t(a)] * fv;
        }
        // SWIFT wraps positions into a periodic box; a position inside is kept as it is.
        if (!ic.box.contains(x)) x = ic.box.wrap(x);
        ic.x.push_back(x);
        ic.v.push_back(v);
        ic.m.push_back(f.m[i] * fm);
        ic.e.push_back(ideal ? f.u[i] * fv * fv : internal_energy(s, 1, 0));
        ic.h.push_back(f.h.empty() || !(f.h[i] > 0) ? h_guess : f.h[i] * fl);
    }
    return ic;
}

template InitialData<1> file_initial<1>(io::KeyReader &, Boundary, const Settings &);
template InitialData<2> file_initial<2>(io::KeyReader &, Boundary, const Settings &);
template InitialData<3> file_initial<3>(io::KeyReader &, Boundary, const Settings &);

} // namespace particula::sph
