#include "particula/io/atomic_file.hpp"

#include <cerrno>
#include <fstream>
#include <system_error>

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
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

void append_text(const std::filesystem::path &target, std::string_view text) {
    const int fd = ::open(target.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
    if (fd < 0)
        throw IoError(fmt::format("{}: cannot open for appending: {}", target.string(),
                                  std::generic_category().message(errno)));
    struct stat st {};
    const off_t before = ::fstat(fd, &st) == 0 ? st.st_size : -1;
    std::size_t done = 0;
    int err = 0;
    while (done < text.size()) {
        const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            err = n < 0 ? errno : ENOSPC;
            break;
        }
        done += static_cast<std::size_t>(n);
    }
    if (err != 0 && before >= 0) {
        // No partial row is left behind; the write's error is the one reported.
        [[maybe_unused]] const int cut = ::ftruncate(fd, before);
    }
    ::close(fd);
    if (err != 0)
        throw IoError(fmt::format("{}: cannot write: {}", target.string(),
                                  std::generic_category().message(err)));
}

} // namespace particula::io
