#pragma once
// Running another program (the plot scripts) with an argument vector, never through a shell:
// paths with spaces, quotes or other shell characters reach it unchanged.
#include <string>
#include <vector>

namespace particula::io {

/// Run `argv[0]` (looked up in PATH when it has no '/') with the arguments `argv`, wait for it
/// and return its exit status: 0 on success, 128 + the signal when a signal ended it, 127 when it
/// could not be started.
int run_program(const std::vector<std::string> &argv);

} // namespace particula::io
