#pragma once
// Initial data of one's own: fields given as expressions of x, y, z on a lattice
// (initial_expression.cpp), or particles read from a snapshot in the SWIFT layout: particula's
// own, or SWIFT's initial-condition files (initial_file.cpp).
#include <array>
#include <cstddef>
#include <vector>

#include "particula/core/box.hpp"
#include "particula/io/keys.hpp"
#include "particula/methods/sph/initial.hpp"
#include "particula/methods/sph/settings.hpp"

namespace particula::sph {

/// initial.density, initial.vx/vy/vz and initial.pressure (or initial.internal_energy) at the
/// points of a lattice of `count` points along x filling the box; each particle's mass is its
/// density times its share of the box's volume.
template <int D>
InitialData<D> expression_initial(io::KeyReader &in, const Box<D> &box,
                                  const std::array<Boundary, D> &boundary, std::size_t count,
                                  Lattice lattice, const Settings &s);

/// A glass of the points of a cubic lattice of the given spacing over the box
/// (particles.lattice = "relaxed"), the same on every run; `iterations` steps of the
/// relaxation (0: the random start).
template <int D>
std::vector<Vec<D>> relaxed_points(const Box<D> &box, Real spacing, int iterations = 120);

/// The particles of initial.file, with the box of its header; `kind` (domain.boundary) applies
/// to the axes the file does not mark periodic.  Values are converted from the file's units to
/// the case's when both are physical.
template <int D>
InitialData<D> file_initial(io::KeyReader &in, Boundary kind, const Settings &s);

} // namespace particula::sph
