#pragma once
// The parts of the extension module particula._particula, one file each.
#include <pybind11/pybind11.h>

namespace particula::python {

void bind_run(pybind11::module_ &m);
void bind_exact(pybind11::module_ &m);
void bind_interpolant(pybind11::module_ &m);

} // namespace particula::python
