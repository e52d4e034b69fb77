#include "particula/io/atomic_file.hpp"

#include <filesystem>
#include <fstream>
#include <iterator>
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

TEST(AtomicFile, AppendedTextArrivesWhole) {
    const fs::path file = fs::temp_directory_path() / "particula_append.csv";
    particula::io::write_text_atomically(file, "a,b\n");
    particula::io::append_text(file, "1,2\n");
    particula::io::append_text(file, "3,4\n");
    std::ifstream in(file);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, "a,b\n1,2\n3,4\n");
    fs::remove(file);
}

TEST(AtomicFile, AnAppendToAFullDeviceReportsTheSystemsError) {
    // /dev/full answers every write with ENOSPC, as a full disk does.
    try {
        particula::io::append_text("/dev/full", "1,2\n");
        ADD_FAILURE() << "no error";
    } catch (const particula::IoError &e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("No space left on device"), std::string::npos) << what;
    }
}
