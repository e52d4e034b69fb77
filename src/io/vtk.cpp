#include "particula/io/vtk.hpp"

#include <cstdint>
#include <cstring>

#include <fmt/format.h>

#include "particula/core/error.hpp"
#include "particula/io/atomic_file.hpp"

namespace particula::io {

namespace {

struct Block {
    std::string xml;
    std::string bytes;
};

template <class T>
std::string raw(const T *data, std::size_t count) {
    const std::uint64_t size = sizeof(T) * count;
    std::string out(sizeof size + size, '\0');
    std::memcpy(out.data(), &size, sizeof size);
    if (size) std::memcpy(out.data() + sizeof size, data, size);
    return out;
}

} // namespace

void write_snapshot_vtu(const std::filesystem::path &file, const Snapshot &s) {
    const std::size_t n = s.size();
    std::vector<Block> point_data;
    std::string appended;
    auto add = [&](std::string &xml, const std::string &type, std::string_view name, int components,
                   std::string bytes) {
        xml += fmt::format("<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" "
                           "format=\"appended\" offset=\"{}\"/>\n",
                           type, name, components, appended.size());
        appended += bytes;
    };
    std::string pd = "<PointData>\n";
    for (const auto &f : s.fields) add(pd, "Float64", f.vtk_name, 1, raw(f.values.data(), n));
    if (!s.velocities.empty())
        add(pd, "Float64", fields::velocities.vtk_name, 3, raw(s.velocities[0].data(), 3 * n));
    std::vector<std::int64_t> ids(s.ids.begin(), s.ids.end());
    add(pd, "Int64", fields::particle_ids.vtk_name, 1, raw(ids.data(), n));
    pd += "</PointData>\n";
    std::string pts = "<Points>\n";
    add(pts, "Float64", fields::coordinates.vtk_name, 3,
        raw(s.coordinates.empty() ? nullptr : s.coordinates[0].data(), 3 * n));
    pts += "</Points>\n";
    std::vector<std::int64_t> conn(n), offs(n);
    std::vector<std::uint8_t> types(n, 1); // VTK_VERTEX
    for (std::size_t i = 0; i < n; ++i) {
        conn[i] = static_cast<std::int64_t>(i);
        offs[i] = static_cast<std::int64_t>(i + 1);
    }
    std::string cells = "<Cells>\n";
    add(cells, "Int64", "connectivity", 1, raw(conn.data(), n));
    add(cells, "Int64", "offsets", 1, raw(offs.data(), n));
    add(cells, "UInt8", "types", 1, raw(types.data(), n));
    cells += "</Cells>\n";
    std::string text = fmt::format(
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
        "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n"
        "<FieldData><DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
        "format=\"ascii\">{:.17g}</DataArray></FieldData>\n"
        "<Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n{}{}{}</Piece>\n</UnstructuredGrid>\n"
        "<AppendedData encoding=\"raw\">\n_",
        s.time, n, n, pd, pts, cells);
    text += appended;
    text += "\n</AppendedData>\n</VTKFile>\n";
    write_text_atomically(file, text);
}

void write_pvd(const std::filesystem::path &file,
               const std::vector<std::pair<Real, std::string>> &entries) {
    std::string text = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n"
                       "<Collection>\n";
    for (const auto &[t, name] : entries)
        text += fmt::format("<DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                            t, name);
    text += "</Collection>\n</VTKFile>\n";
    write_text_atomically(file, text);
}

namespace {

/// snapshot_NNNN.vtu per snapshot, and snapshots.pvd rewritten after each one so that an
/// interrupted run leaves a collection of what it wrote.
class VtkWriter final : public SnapshotWriter {
public:
    explicit VtkWriter(std::filesystem::path dir) : m_dir(std::move(dir)) {}
    void write(std::size_t index, const Snapshot &s) override {
        const std::string name = snapshot_stem(index) + ".vtu";
        write_snapshot_vtu(m_dir / name, s);
        m_entries.emplace_back(s.time, name);
        write_pvd(m_dir / "snapshots.pvd", m_entries);
    }
    void resume(const std::vector<std::pair<std::size_t, Real>> &written) override {
        m_entries.clear();
        for (const auto &[index, time] : written)
            m_entries.emplace_back(time, snapshot_stem(index) + ".vtu");
    }

private:
    std::filesystem::path m_dir;
    std::vector<std::pair<Real, std::string>> m_entries;
};

} // namespace

std::unique_ptr<SnapshotWriter> make_vtk_writer(const std::filesystem::path &dir,
                                                const SnapshotInfo &) {
    return std::make_unique<VtkWriter>(dir);
}

} // namespace particula::io
