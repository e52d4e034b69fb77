#include "particula/io/atomic_file.hpp"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "particula/core/error.hpp"

namespace fs = std::filesystem;

TEST(AtomicFile, AFailedRenameReportsItsOwnErrorAndLeavesNoTemporary) {
    const fs::path dir = fs::temp_directory_path() / "particula_atomic_file";
    fs::remove_all(dir);
    fs::create_directories(dir / "target" / "inside"); // a non-empty directory cannot be replaced
    try {
        particula::io::write_text_atomically(dir / "target", "text");
        ADD_FAILURE() << "no error";
    } catch (const particula::IoError &e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("cannot write"), std::string::npos) << what;
        EXPECT_EQ(what.find("Success"), std::string::npos) << what;
    }
    for (const auto &entry : fs::directory_iterator(dir))
        EXPECT_EQ(entry.path().filename(), "target") << "left: " << entry.path();
    fs::remove_all(dir);
}
