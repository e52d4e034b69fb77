// particula._particula.sph: the library's SPH interpolant (include/particula/methods/sph/
// interpolant.hpp) of any field at any points, for NumPy arrays.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "particula/core/error.hpp"
#include "particula/methods/sph/interpolant.hpp"

namespace particula::python {

namespace {

namespace py = pybind11;
using Values = py::array_t<Real, py::array::c_style | py::array::forcecast>;

sph::InterpolantForm form_from_name(const std::string &name) {
    if (name == "plain") return sph::InterpolantForm::plain;
    if (name == "shepard") return sph::InterpolantForm::shepard;
    if (name == "linear") return sph::InterpolantForm::linear;
    throw InputError(fmt::format("interpolant form '{}': expected plain, shepard or linear", name));
}

/// Rows of an (n, D) array (or an (n,) array when D = 1) as vectors.
template <int D>
std::vector<Vec<D>> rows(const Values &a, const char *what) {
    const bool flat = D == 1 && a.ndim() == 1;
    if (!flat && (a.ndim() != 2 || a.shape(1) != D))
        throw InputError(fmt::format("{}: expected an array of shape (n, {})", what, D));
    std::vector<Vec<D>> out(std::size_t(a.shape(0)));
    const Real *p = a.data();
    for (std::size_t i = 0; i < out.size(); ++i)
        for (int d = 0; d < D; ++d) out[i][d] = p[i * D + std::size_t(d)];
    return out;
}

std::span<const Real> column(const Values &a, std::size_t n, const char *what) {
    if (a.ndim() != 1 || std::size_t(a.shape(0)) != n)
        throw InputError(fmt::format("{}: expected {} values, one per particle", what, n));
    return {a.data(), n};
}

/// The box the particles live in: the one given, or their bounding box widened by the largest h.
template <int D>
Box<D> cloud_box(const std::vector<Vec<D>> &x, std::span<const Real> h,
                 const std::optional<std::vector<Real>> &lo,
                 const std::optional<std::vector<Real>> &hi, const std::vector<bool> &periodic) {
    Vec<D> a{}, b{};
    std::array<bool, D> per{};
    Real hmax = 0;
    for (const Real hi_ : h) hmax = std::max(hmax, hi_);
    for (int d = 0; d < D; ++d) {
        a[d] = b[d] = x.empty() ? 0 : x[0][d];
        for (const auto &p : x) a[d] = std::min(a[d], p[d]), b[d] = std::max(b[d], p[d]);
        a[d] -= 2 * hmax + 1e-12;
        b[d] += 2 * hmax + 1e-12;
        if (lo) a[d] = lo->at(std::size_t(d));
        if (hi) b[d] = hi->at(std::size_t(d));
        per[std::size_t(d)] = d < int(periodic.size()) && periodic[std::size_t(d)];
    }
    return Box<D>(a, b, per);
}

template <int D>
py::tuple interpolate(const Values &positions, const Values &m, const Values &rho, const Values &h,
                      const Values &f, const Values &points, const std::string &kernel,
                      const std::string &form, const std::optional<std::vector<Real>> &lo,
                      const std::optional<std::vector<Real>> &hi,
                      const std::vector<bool> &periodic) {
    const auto x = rows<D>(positions, "positions");
    const auto at = rows<D>(points, "points");
    const std::size_t n = x.size();
    const auto hs = column(h, n, "h");
    const sph::ParticleCloud<D> cloud{cloud_box<D>(x, hs, lo, hi, periodic), x, column(m, n, "m"),
                                      column(rho, n, "rho"), hs};
    auto r = sph::interpolate<D>(kernels::kernel_from_name(kernel), cloud, column(f, n, "f"), at,
                                 form_from_name(form));
    Values value(py::ssize_t(at.size())), gradient({py::ssize_t(at.size()), py::ssize_t(D)});
    for (std::size_t k = 0; k < at.size(); ++k) {
        value.mutable_data()[k] = r.value[k];
        for (int d = 0; d < D; ++d)
            gradient.mutable_data()[k * D + std::size_t(d)] = r.gradient[k][d];
    }
    return py::make_tuple(value, gradient);
}

} // namespace

void bind_interpolant(py::module_ &m) {
    auto s = m.def_submodule("sph", "The SPH interpolant of particle fields");
    s.def(
        "interpolate",
        [](const Values &positions, const Values &mass, const Values &rho, const Values &h,
           const Values &f, const Values &points, const std::string &kernel,
           const std::string &form, const std::optional<std::vector<Real>> &lo,
           const std::optional<std::vector<Real>> &hi, const std::vector<bool> &periodic) {
            const int dim = positions.ndim() == 1 ? 1 : int(positions.shape(1));
            if (dim == 1)
                return interpolate<1>(positions, mass, rho, h, f, points, kernel, form, lo, hi,
                                      periodic);
            if (dim == 2)
                return interpolate<2>(positions, mass, rho, h, f, points, kernel, form, lo, hi,
                                      periodic);
            if (dim == 3)
                return interpolate<3>(positions, mass, rho, h, f, points, kernel, form, lo, hi,
                                      periodic);
            throw InputError("positions: expected 1, 2 or 3 columns");
        },
        py::arg("positions"), py::arg("m"), py::arg("rho"), py::arg("h"), py::arg("f"),
        py::arg("points"), py::arg("kernel") = "cubic", py::arg("form") = "shepard",
        py::arg("lo") = py::none(), py::arg("hi") = py::none(),
        py::arg("periodic") = std::vector<bool>{},
        "(value, gradient) of the field f at the points: the SPH sum over the particles with "
        "their own h; form 'plain' (sum V W f), 'shepard' (divided by sum V W: constants exact) "
        "or 'linear' (first-order corrected: linear fields exact).  NaN where no particle "
        "reaches (corrected forms).  lo, hi, periodic: the box (default: the particles' "
        "bounding box, not periodic).");
}

} // namespace particula::python
