#pragma once
// The one place where the floating-point type of the whole library is chosen.
#include <cstddef>
#include <cstdint>

namespace particula {

using Real = double;
using Index = std::size_t;
using ParticleId = std::uint64_t;

} // namespace particula
