# cmake -DSOURCE_DIR=<repository> -DOUTPUT=<file.cpp> -P git_revision.cmake
# Writes the source of particula::run::git_revision() with the repository's current revision.
# Run at every build; the file is rewritten only when the revision changed, so an unchanged
# revision rebuilds nothing.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY "${SOURCE_DIR}"
                OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE failed ERROR_QUIET)
if(failed OR NOT revision)
  set(revision "unknown")
endif()
set(text "// Written by cmake/git_revision.cmake at build time.
#include \"particula/run/build_info.hpp\"

namespace particula::run {

std::string git_revision() { return \"${revision}\"; }

} // namespace particula::run
")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUTPUT}" "${text}")
endif()
