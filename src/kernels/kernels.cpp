#include "particula/kernels/kernels.hpp"

#include <array>
#include <string>

namespace particula::kernels {

namespace {

struct Named {
    std::string_view name;
    KernelKind kind;
};

constexpr std::array<Named, 5> kNames{{{"cubic", KernelKind::cubic},
                                       {"quintic", KernelKind::quintic},
                                       {"wendland_c2", KernelKind::wendland_c2},
                                       {"wendland_c4", KernelKind::wendland_c4},
                                       {"wendland_c6", KernelKind::wendland_c6}}};

} // namespace

std::string_view kernel_names() { return "cubic, quintic, wendland_c2, wendland_c4, wendland_c6"; }

KernelKind kernel_from_name(std::string_view name) {
    for (const auto &n : kNames)
        if (n.name == name) return n.kind;
    throw InputError("unknown kernel '" + std::string(name) + "': allowed are " +
                     std::string(kernel_names()));
}

std::string_view kernel_name(KernelKind kind) {
    for (const auto &n : kNames)
        if (n.kind == kind) return n.name;
    throw InputError("unknown kernel kind");
}

} // namespace particula::kernels
