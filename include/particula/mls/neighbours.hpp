#pragma once
// Neighbour selection for MLS fits: by radius or by the k nearest points.  Brute force in any
// dimension (the reference, and enough for small point sets), and a sorted search along a line
// for 1D methods.  Positions are borrowed, never copied.
#include <cstddef>
#include <span>
#include <vector>

#include "particula/core/types.hpp"
#include "particula/core/vec.hpp"

namespace particula::mls {

/// Indices of the points with |x_i - centre| <= radius, in increasing index order.
template <int D>
std::vector<Index> within_radius(std::span<const Vec<D>> points, const Vec<D> &centre, Real radius);

/// Indices of the k points nearest to centre, nearest first (ties by index).  k is capped at
/// the number of points.
template <int D>
std::vector<Index> k_nearest(std::span<const Vec<D>> points, const Vec<D> &centre, std::size_t k);

/// The points of a sorted line x_0 <= x_1 <= ... that a 1D fit around x_c = x[centre] uses:
/// the contiguous window [first, last) of the k nearest points (the centre included).
struct Window {
    std::size_t first = 0;
    std::size_t last = 0;
    std::size_t size() const { return last - first; }
};

/// The k nearest points of x[centre] in the sorted array x, as a window.
Window nearest_window(std::span<const Real> x, std::size_t centre, std::size_t k);

/// Every point of the sorted array x within `radius` of x[centre]; widened to the k nearest
/// when fewer than `min_count` points lie inside, so that fronts keep a usable stencil.
Window radius_window(std::span<const Real> x, std::size_t centre, Real radius,
                     std::size_t min_count);

} // namespace particula::mls
