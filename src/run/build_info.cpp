#include "particula/run/build_info.hpp"

#include <cstdlib>

#include <fmt/format.h>

namespace particula::run {

std::string version() { return PARTICULA_VERSION; }
// git_revision() is in a source written at build time (cmake/git_revision.cmake).

std::string compiler() {
#if defined(__clang__)
    return fmt::format("clang {}.{}.{}", __clang_major__, __clang_minor__, __clang_patchlevel__);
#elif defined(__GNUC__)
    return fmt::format("g++ {}.{}.{}", __GNUC__, __GNUC_MINOR__, __GNUC_PATCHLEVEL__);
#else
    return "unknown";
#endif
}

namespace {
/// $var, else `installed` beside the running program (<prefix>/bin/particula ->
/// <prefix>/share/...), else the source tree's `built_in`: an installed program uses its own
/// installed files even when the source tree it was built from is still there.
std::filesystem::path data_dir(const char *var, const char *built_in, const char *installed) {
    if (const char *env = std::getenv(var); env && *env) return env;
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const auto candidate = exe.parent_path().parent_path() / installed;
        if (std::filesystem::is_directory(candidate, ec)) return candidate;
    }
    return built_in;
}
} // namespace

std::filesystem::path cases_dir() {
    return data_dir("PARTICULA_CASES_DIR", PARTICULA_CASES_DIR, "share/particula/cases");
}

std::filesystem::path python_dir() {
    return data_dir("PARTICULA_PYTHON_DIR", PARTICULA_PYTHON_DIR, "share/particula/python");
}

std::filesystem::path python_package_dir() {
    if (const char *env = std::getenv("PARTICULA_PACKAGE_DIR"); env && *env) return env;
    return PARTICULA_PACKAGE_DIR;
}

std::string python_interpreter() {
    if (const char *env = std::getenv("PARTICULA_PYTHON"); env && *env) return env;
    if (std::filesystem::exists("/usr/bin/python3")) return "/usr/bin/python3";
    return "python3";
}

} // namespace particula::run
