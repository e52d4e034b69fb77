#include "particula/io/atomic_file.hpp"

#include <cerrno>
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
        std::error_code ignored; // removing the temporary must not overwrite the rename's error
        fs::remove(tmp, ignored);
        throw IoError(fmt::format("{}: cannot write: {}", target.string(), ec.message()));
    }
}

void write_text_atomically(const std::filesystem::path &target, std::string_view text) {
    write_atomically(target, [&](const std::filesystem::path &tmp) {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out)
            throw IoError(fmt::format("{}: cannot open for writing: {}", target.string(),
                                      std::generic_category().message(errno)));
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
        out.close();
        if (!out)
            throw IoError(fmt::format("{}: write failed: {}", target.string(),
                                      std::generic_category().message(errno)));
    });
}

} // namespace particula::io
