#include "convert.hpp"

#include <array>
#include <string>

namespace particula::python {

py::dict table_dict(Table &&t) {
    py::dict d;
    for (std::size_t c = 0; c < t.names.size(); ++c) {
        const auto n = static_cast<py::ssize_t>(t.columns[c].size());
        d[py::str(t.names[c])] = owning_array(std::move(t.columns[c]), {n});
    }
    return d;
}

namespace {

std::vector<Real> flatten(std::vector<std::array<Real, 3>> &&rows) {
    std::vector<Real> flat;
    flat.reserve(rows.size() * 3);
    for (const auto &r : rows) flat.insert(flat.end(), r.begin(), r.end());
    rows.clear();
    return flat;
}

} // namespace

py::dict snapshot_dict(Snapshot &&s) {
    py::dict d;
    const auto n = static_cast<py::ssize_t>(s.size());
    d["time"] = s.time;
    d["step"] = s.step;
    d["dimension"] = s.dimension;
    d["box_lo"] = py::make_tuple(s.box_lo[0], s.box_lo[1], s.box_lo[2]);
    d["box_size"] = py::make_tuple(s.box_size[0], s.box_size[1], s.box_size[2]);
    d["periodic"] = py::make_tuple(s.periodic[0], s.periodic[1], s.periodic[2]);
    py::dict fields, csv;
    fields[py::str(fields::coordinates.hdf5_name)] =
        owning_array(flatten(std::move(s.coordinates)), {n, 3});
    if (!s.velocities.empty())
        fields[py::str(fields::velocities.hdf5_name)] =
            owning_array(flatten(std::move(s.velocities)), {n, 3});
    fields[py::str(fields::particle_ids.hdf5_name)] = owning_array(std::move(s.ids), {n});
    for (auto &f : s.fields) {
        const py::str name(f.hdf5_name);
        csv[name] = py::str(f.csv_name);
        fields[name] = owning_array(std::move(f.values), {n});
    }
    d["fields"] = fields;
    d["csv_names"] = csv;
    py::dict curves;
    for (auto &c : s.curves) curves[py::str(c.name)] = table_dict(std::move(c.table));
    d["curves"] = curves;
    py::dict scheme;
    for (const auto &[k, v] : s.scheme) scheme[py::str(k)] = v;
    d["scheme"] = scheme;
    return d;
}

py::dict errors_dict(const std::vector<FieldError> &errors) {
    py::dict d;
    for (const auto &e : errors) {
        py::dict norms;
        norms["L1"] = e.l1;
        norms["L2"] = e.l2;
        norms["Linf"] = e.linf;
        d[py::str(e.field)] = norms;
    }
    return d;
}

py::dict totals_dict(const std::vector<Total> &totals) {
    py::dict d;
    for (const auto &[name, value] : totals) d[py::str(name)] = value;
    return d;
}

py::dict units_dict(const io::UnitSystem &u) {
    py::dict d;
    d["system"] = u.describe();
    d["length"] = u.length;
    d["mass"] = u.mass;
    d["time"] = u.time;
    d["length_cgs"] = u.length_cgs;
    d["mass_cgs"] = u.mass_cgs;
    d["time_cgs"] = u.time_cgs;
    return d;
}

} // namespace particula::python
