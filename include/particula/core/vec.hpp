#pragma once
// A small fixed-size vector for positions and velocities in D = 1, 2, 3 dimensions.
#include <array>
#include <cmath>
#include <cstddef>

#include "particula/core/types.hpp"

namespace particula {

template <int D>
struct Vec {
    static_assert(D >= 1 && D <= 3, "particula supports 1, 2 and 3 dimensions");
    static constexpr int dim = D;
    std::array<Real, D> c{};

    constexpr Real &operator[](int i) { return c[static_cast<std::size_t>(i)]; }
    constexpr Real operator[](int i) const { return c[static_cast<std::size_t>(i)]; }

    static constexpr Vec zero() { return Vec{}; }
    static constexpr Vec filled(Real v) {
        Vec r;
        for (int i = 0; i < D; ++i) r[i] = v;
        return r;
    }

    constexpr Vec &operator+=(const Vec &o) {
        for (int i = 0; i < D; ++i) c[std::size_t(i)] += o[i];
        return *this;
    }
    constexpr Vec &operator-=(const Vec &o) {
        for (int i = 0; i < D; ++i) c[std::size_t(i)] -= o[i];
        return *this;
    }
    constexpr Vec &operator*=(Real s) {
        for (auto &v : c) v *= s;
        return *this;
    }
    constexpr Vec &operator/=(Real s) {
        for (auto &v : c) v /= s;
        return *this;
    }
    friend constexpr Vec operator+(Vec a, const Vec &b) { return a += b; }
    friend constexpr Vec operator-(Vec a, const Vec &b) { return a -= b; }
    friend constexpr Vec operator-(Vec a) {
        for (auto &v : a.c) v = -v;
        return a;
    }
    friend constexpr Vec operator*(Vec a, Real s) { return a *= s; }
    friend constexpr Vec operator*(Real s, Vec a) { return a *= s; }
    friend constexpr Vec operator/(Vec a, Real s) { return a /= s; }
    friend constexpr bool operator==(const Vec &, const Vec &) = default;
};

template <int D>
constexpr Real dot(const Vec<D> &a, const Vec<D> &b) {
    Real s = 0;
    for (int i = 0; i < D; ++i) s += a[i] * b[i];
    return s;
}
template <int D>
constexpr Real norm2(const Vec<D> &a) {
    return dot(a, a);
}
template <int D>
inline Real norm(const Vec<D> &a) {
    return std::sqrt(norm2(a));
}

/// Zero-padded three-component copy, the layout of snapshot files.
template <int D>
constexpr std::array<Real, 3> pad3(const Vec<D> &a) {
    std::array<Real, 3> r{0, 0, 0};
    for (int i = 0; i < D; ++i) r[std::size_t(i)] = a[i];
    return r;
}

} // namespace particula
