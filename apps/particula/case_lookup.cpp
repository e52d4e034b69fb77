#include <fmt/format.h>

#include "commands.hpp"
#include "particula/core/error.hpp"
#include "particula/run/build_info.hpp"

namespace particula::cli {

std::filesystem::path resolve_case(const std::string &case_or_file) {
    namespace fs = std::filesystem;
    const fs::path as_path(case_or_file);
    if (fs::is_regular_file(as_path)) return as_path;
    if (as_path.extension() != ".toml" && as_path.parent_path().empty()) {
        const fs::path built_in = run::cases_dir() / (case_or_file + ".toml");
        if (fs::is_regular_file(built_in)) return built_in;
        throw InputError(
            fmt::format("{}: no such built-in case or file (see 'particula list')", case_or_file));
    }
    throw InputError(fmt::format("{}: no such file", case_or_file));
}

} // namespace particula::cli
