#pragma once
// Files are written under a temporary name in the same directory and renamed when complete, so
// an interrupted run never leaves a truncated file behind.
#include <filesystem>
#include <functional>
#include <string_view>

namespace particula::io {

/// Call `write(tmp)` to write the file at a temporary path, then rename it to `target`.
/// On failure the temporary file is removed and IoError is thrown.
void write_atomically(const std::filesystem::path &target,
                      const std::function<void(const std::filesystem::path &)> &write);

/// Write a text file atomically.
void write_text_atomically(const std::filesystem::path &target, std::string_view text);

/// Append `text` to the existing file `target` whole or not at all: after a failed write (a
/// full disk) the file is cut back to its former length and IoError is thrown.
void append_text(const std::filesystem::path &target, std::string_view text);

} // namespace particula::io
