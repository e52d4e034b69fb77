// The extension module particula._particula; the package particula (python/particula/) wraps
// it.  The library's errors become Python exceptions with the same messages as the program's.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "particula/core/error.hpp"
#include "particula/run/build_info.hpp"

PYBIND11_MODULE(_particula, m) {
    namespace py = pybind11;
    m.doc() = "particula: particle methods for partial differential equations";
    // Translators are tried newest first: the base class is registered before its children.
    auto base = py::register_exception<particula::Error>(m, "Error", PyExc_RuntimeError);
    py::register_exception<particula::InputError>(m, "InputError", PyExc_ValueError);
    py::register_exception<particula::IoError>(m, "IoError", PyExc_OSError);
    py::register_exception<particula::RunError>(m, "RunError", base.ptr());
    m.attr("__version__") = particula::run::version();
    particula::python::bind_run(m);
    particula::python::bind_exact(m);
    particula::python::bind_interpolant(m);
}
