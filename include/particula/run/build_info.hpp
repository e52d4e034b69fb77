#pragma once
// What the program knows about its own build: recorded in run.json and in snapshots.
#include <filesystem>
#include <string>

namespace particula::run {

std::string version();
std::string git_revision();
std::string compiler();
/// Built-in cases: $PARTICULA_CASES_DIR, else share/particula/cases of the prefix the running
/// program is installed in (<prefix>/bin), else the source tree's cases/.
std::filesystem::path cases_dir();
/// Plot scripts: $PARTICULA_PYTHON_DIR, else the installed share/particula/python, else the
/// source tree's python/.
std::filesystem::path python_dir();
/// Where the build tree puts the Python package particula ($PARTICULA_PACKAGE_DIR overrides it);
/// an installed package is found on the interpreter's own path.
std::filesystem::path python_package_dir();
/// The Python that has Debian's matplotlib: $PARTICULA_PYTHON, else /usr/bin/python3, else python3.
std::string python_interpreter();

} // namespace particula::run
