#include "particula/mls/neighbours.hpp"

#include <algorithm>
#include <numeric>

#include "particula/core/error.hpp"

namespace particula::mls {

template <int D>
std::vector<Index> within_radius(std::span<const Vec<D>> points, const Vec<D> &centre,
                                 Real radius) {
    std::vector<Index> out;
    const Real r2 = radius * radius;
    for (std::size_t i = 0; i < points.size(); ++i)
        if (norm2(points[i] - centre) <= r2) out.push_back(i);
    return out;
}

template <int D>
std::vector<Index> k_nearest(std::span<const Vec<D>> points, const Vec<D> &centre, std::size_t k) {
    k = std::min(k, points.size());
    std::vector<Index> idx(points.size());
    std::iota(idx.begin(), idx.end(), Index(0));
    std::vector<Real> d2(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) d2[i] = norm2(points[i] - centre);
    auto closer = [&](Index a, Index b) { return d2[a] < d2[b] || (d2[a] == d2[b] && a < b); };
    std::partial_sort(idx.begin(), idx.begin() + std::ptrdiff_t(k), idx.end(), closer);
    idx.resize(k);
    return idx;
}

Window nearest_window(std::span<const Real> x, std::size_t centre, std::size_t k) {
    PARTICULA_ASSERT(centre < x.size());
    k = std::min(k, x.size());
    Window w{centre, centre + 1};
    const Real xc = x[centre];
    while (w.size() < k) {
        const bool can_left = w.first > 0;
        const bool can_right = w.last < x.size();
        if (can_left && (!can_right || xc - x[w.first - 1] <= x[w.last] - xc))
            --w.first;
        else
            ++w.last;
    }
    return w;
}

Window radius_window(std::span<const Real> x, std::size_t centre, Real radius,
                     std::size_t min_count) {
    PARTICULA_ASSERT(centre < x.size());
    Window w{centre, centre + 1};
    const Real xc = x[centre];
    while (w.first > 0 && xc - x[w.first - 1] <= radius) --w.first;
    while (w.last < x.size() && x[w.last] - xc <= radius) ++w.last;
    if (w.size() >= min_count) return w;
    return nearest_window(x, centre, min_count);
}

template std::vector<Index> within_radius<1>(std::span<const Vec<1>>, const Vec<1> &, Real);
template std::vector<Index> within_radius<2>(std::span<const Vec<2>>, const Vec<2> &, Real);
template std::vector<Index> within_radius<3>(std::span<const Vec<3>>, const Vec<3> &, Real);
template std::vector<Index> k_nearest<1>(std::span<const Vec<1>>, const Vec<1> &, std::size_t);
template std::vector<Index> k_nearest<2>(std::span<const Vec<2>>, const Vec<2> &, std::size_t);
template std::vector<Index> k_nearest<3>(std::span<const Vec<3>>, const Vec<3> &, std::size_t);

} // namespace particula::mls
