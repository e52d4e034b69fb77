#include "particula/kernels/kernels.hpp"

#include <string>

namespace particula::kernels {

std::string_view kernel_names() {
    static const std::string joined = [] {
        std::string out;
        for (std::string_view n : AllKernels::names) {
            if (!out.empty()) out += ", ";
            out += n;
        }
        return out;
    }();
    return joined;
}

KernelKind kernel_from_name(std::string_view name) {
    for (std::size_t i = 0; i < AllKernels::size; ++i)
        if (AllKernels::names[i] == name) return KernelKind{i};
    throw InputError("unknown kernel '" + std::string(name) + "': allowed are " +
                     std::string(kernel_names()));
}

std::string_view kernel_name(KernelKind kind) {
    if (kind.index >= AllKernels::size) throw InputError("unknown kernel kind");
    return AllKernels::names[kind.index];
}

} // namespace particula::kernels
