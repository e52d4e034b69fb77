// particula._particula: the exact solutions and the SPH kernels as functions of NumPy arrays.
#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "convert.hpp"
#include "particula/exact/euler_riemann.hpp"
#include "particula/exact/scalar_hopf.hpp"
#include "particula/exact/scalar_riemann.hpp"
#include "particula/exact/sedov.hpp"
#include "particula/exact/shallow_water.hpp"
#include "particula/expr/expression.hpp"
#include "particula/flux/flux.hpp"
#include "particula/kernels/kernels.hpp"

namespace particula::python {

namespace {

using Values = py::array_t<Real, py::array::c_style | py::array::forcecast>;

/// f(x) for every element of `x`, as an array of the same shape.
template <class F>
py::array map(const Values &x, F &&f) {
    Values out(std::vector<py::ssize_t>(x.shape(), x.shape() + x.ndim()));
    const Real *in = x.data();
    Real *o = out.mutable_data();
    for (py::ssize_t i = 0; i < x.size(); ++i) o[i] = f(in[i]);
    return out;
}

/// Several named results per point: {name: array}.
template <std::size_t N, class F>
py::dict map_fields(const Values &x, const std::array<const char *, N> &names, F &&f) {
    std::array<Values, N> out;
    const std::vector<py::ssize_t> shape(x.shape(), x.shape() + x.ndim());
    for (auto &o : out) o = Values(shape);
    const Real *in = x.data();
    for (py::ssize_t i = 0; i < x.size(); ++i) {
        const std::array<Real, N> v = f(in[i]);
        for (std::size_t k = 0; k < N; ++k) out[k].mutable_data()[i] = v[k];
    }
    py::dict d;
    for (std::size_t k = 0; k < N; ++k) d[names[k]] = out[k];
    return d;
}

exact::EulerState euler_state(const std::vector<Real> &s) {
    if (s.size() != 3) throw InputError("an Euler state is (rho, u, p)");
    return {s[0], s[1], s[2]};
}

/// u0 as a function: an expression in x, or a Python callable of one float.
std::function<Real(Real)> initial_function(const py::object &u0) {
    if (py::isinstance<py::str>(u0)) {
        auto e = expr::Expression::parse(u0.cast<std::string>(), {"x"});
        return [e](Real x) { return e(x); };
    }
    auto f = u0.cast<std::function<Real(Real)>>();
    return f;
}

void bind_kernels(py::module_ &m) {
    auto k = m.def_submodule("kernels", "SPH kernels W(r, h) in 1, 2 and 3 dimensions");
    k.def("names", [] {
        std::vector<std::string> out;
        for (const auto n : kernels::AllKernels::names) out.emplace_back(n);
        return out;
    });
    auto eval = [](const std::string &name, const Values &r, Real h, int dim, bool gradient) {
        if (dim < 1 || dim > 3) throw InputError("dimension must be 1, 2 or 3");
        const auto kind = kernels::kernel_from_name(name);
        auto apply = [&](auto kernel) {
            using K = decltype(kernel);
            return map(r, [&](Real q) { return gradient ? K::dw_dr(q, h) : K::w(q, h); });
        };
        if (dim == 1) return kernels::with_kernel<1>(kind, apply);
        if (dim == 2) return kernels::with_kernel<2>(kind, apply);
        return kernels::with_kernel<3>(kind, apply);
    };
    k.def(
        "w",
        [eval](const std::string &name, const Values &r, Real h, int dim) {
            return eval(name, r, h, dim, false);
        },
        py::arg("name"), py::arg("r"), py::arg("h"), py::arg("dimension") = 3,
        "The kernel W(r, h), normalised in `dimension` dimensions.");
    k.def(
        "dw_dr",
        [eval](const std::string &name, const Values &r, Real h, int dim) {
            return eval(name, r, h, dim, true);
        },
        py::arg("name"), py::arg("r"), py::arg("h"), py::arg("dimension") = 3,
        "The radial derivative dW/dr.");
}

} // namespace

void bind_exact(py::module_ &m) {
    auto e = m.def_submodule("exact", "Exact solutions");
    e.def(
        "euler_riemann",
        [](const std::vector<Real> &left, const std::vector<Real> &right, Real gamma,
           const Values &x, Real t, Real x0) {
            const exact::EulerRiemann rp(euler_state(left), euler_state(right), gamma, x0);
            return map_fields<4>(x, {"rho", "u", "p", "e"}, [&](Real xi) {
                const auto s = rp.sample(xi, t);
                return std::array<Real, 4>{s.rho, s.u, s.p, s.e};
            });
        },
        py::arg("left"), py::arg("right"), py::arg("gamma"), py::arg("x"), py::arg("t"),
        py::arg("x0") = 0);
    e.def(
        "sedov",
        [](const Values &r, Real t, int j, Real gamma, Real energy, Real rho0, Real p_ambient) {
            const exact::Sedov s(j, gamma, energy, rho0, p_ambient);
            return map_fields<4>(r, {"rho", "v", "p", "e"}, [&](Real ri) {
                const auto p = s.sample(ri, t);
                return std::array<Real, 4>{p.rho, p.u, p.p, p.e};
            });
        },
        py::arg("r"), py::arg("t"), py::arg("geometry") = 3, py::arg("gamma") = 1.4,
        py::arg("energy") = 1.0, py::arg("rho0") = 1.0, py::arg("p_ambient") = 0.0);
    e.def(
        "stoker",
        [](const std::vector<Real> &left, const std::vector<Real> &right, Real g, const Values &x,
           Real t, Real x0) {
            if (left.size() != 2 || right.size() != 2)
                throw InputError("a shallow-water state is (depth, velocity)");
            const exact::ShallowWaterRiemann rp({left[0], left[1]}, {right[0], right[1]}, g, x0);
            return map_fields<2>(x, {"depth", "u"}, [&](Real xi) {
                const auto s = rp.sample(xi, t);
                return std::array<Real, 2>{s.depth, s.velocity};
            });
        },
        py::arg("left"), py::arg("right"), py::arg("g"), py::arg("x"), py::arg("t"),
        py::arg("x0") = 0);
    e.def(
        "scalar_riemann",
        [](const std::string &flux, Real ul, Real ur, const Values &x, Real t, Real x0) {
            const exact::ScalarRiemann rp(flux::Flux::from_spec(flux), ul, ur, x0);
            return map(x, [&](Real xi) { return rp.value(xi, t); });
        },
        py::arg("flux"), py::arg("ul"), py::arg("ur"), py::arg("x"), py::arg("t"),
        py::arg("x0") = 0);
    e.def(
        "lax_oleinik",
        [](const std::string &flux, const py::object &u0, const Values &x, Real t,
           std::vector<Real> u_range, Real period, Real lo) {
            const auto f = initial_function(u0);
            if (u_range.empty()) {
                // The range of u0 where the characteristics reaching x can start.
                const Real *px = x.data();
                const auto [a, b] = std::minmax_element(px, px + x.size());
                const Real width = x.size() ? *b - *a + 1 : 1;
                const Real from = period > 0 ? lo : *a - width,
                           to = period > 0 ? lo + period : *b + width;
                Real umin = f(from), umax = umin;
                for (int k = 1; k <= 4000; ++k) {
                    const Real u = f(from + (to - from) * k / 4000);
                    umin = std::min(umin, u);
                    umax = std::max(umax, u);
                }
                u_range = {umin, umax};
            }
            if (u_range.size() != 2) throw InputError("u_range is (u_min, u_max)");
            const exact::ScalarHopf hopf(flux::Flux::from_spec(flux), f, u_range[0], u_range[1],
                                         period, lo);
            return map(x, [&](Real xi) { return hopf.value(xi, t); });
        },
        py::arg("flux"), py::arg("u0"), py::arg("x"), py::arg("t"),
        py::arg("u_range") = std::vector<Real>{}, py::arg("period") = 0.0, py::arg("lo") = 0.0);
    bind_kernels(m);
}

} // namespace particula::python
