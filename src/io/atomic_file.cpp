#include "particula/io/atomic_file.hpp"

#include <fstream>
#include <system_error>

#include <fmt/format.h>
#include <unistd.h>

#include "particula/core/error.hpp"

namespace particula::io {

void write_atomically(const std::filesystem::path &target,
                      const std::function<void(const std::filesystem::path &)> &write) {
    namespace fs = std::filesystem;
    const fs::path tmp =
        target.parent_path() / fmt::format(".{}.tmp{}", target.filename().string(), ::getpid());
    try {
        write(tmp);
    } catch (...) {
        std::error_code ec;
        fs::remove(tmp, ec);
        throw;
    }
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) {
        fs::remove(tmp, ec);
        throw IoError(fmt::format("{}: cannot write: {}", target.string(), ec.message()));
    }
}

void write_text_atomically(const std::filesystem::path &target, std::string_view text) {
    write_atomically(target, [&](const std::filesystem::path &tmp) {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw IoError(fmt::format("{}: cannot open for writing", target.string()));
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
        out.close();
        if (!out) throw IoError(fmt::format("{}: write failed", target.string()));
    });
}

} // namespace particula::io
