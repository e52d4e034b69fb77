#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "commands.hpp"
#include "particula/io/config.hpp"
#include "particula/run/build_info.hpp"
#include "particula/run/registry.hpp"

namespace particula::cli {

int cmd_list() {
    namespace fs = std::filesystem;
    struct Row {
        std::string name, method, description;
    };
    std::vector<Row> rows;
    const fs::path dir = run::cases_dir();
    if (fs::is_directory(dir))
        for (const auto &entry : fs::directory_iterator(dir)) {
            if (entry.path().extension() != ".toml") continue;
            Row row{entry.path().stem().string(), "?", ""};
            try {
                auto cfg = io::Config::from_file(entry.path());
                row.method = cfg.string("method", "?");
                row.description = cfg.string("description", "");
            } catch (const Error &e) {
                row.description = fmt::format("(unreadable: {})", e.what());
            }
            rows.push_back(row);
        }
    std::sort(rows.begin(), rows.end(), [](const Row &a, const Row &b) {
        return a.method != b.method ? a.method < b.method : a.name < b.name;
    });
    std::size_t w = 4, wm = 6;
    for (const auto &r : rows) {
        w = std::max(w, r.name.size());
        wm = std::max(wm, r.method.size());
    }
    fmt::print("{:<{}}  {:<{}}  {}\n", "case", w, "method", wm, "description");
    for (const auto &r : rows)
        fmt::print("{:<{}}  {:<{}}  {}\n", r.name, w, r.method, wm, r.description);
    fmt::print("\nMethods:\n");
    for (const auto &m : run::methods()) fmt::print("  {:<18} {}\n", m.name, m.summary);
    fmt::print(
        "\nCases are read from {}; run one with 'particula run CASE', or pass a TOML file.\n",
        dir.string());
    return 0;
}

} // namespace particula::cli
