#pragma once
// Reads a Markdown table of a file in docs/, for tests that check a table against the list it
// documents.
#include <fstream>
#include <string>
#include <vector>

namespace particula::docs_test {

inline std::string trim(const std::string &s) {
    const auto a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

/// The cells of a row "| a | b |", trimmed.
inline std::vector<std::string> cells(const std::string &row) {
    std::vector<std::string> out;
    std::size_t at = 1;
    for (std::size_t next; (next = row.find('|', at)) != std::string::npos; at = next + 1)
        out.push_back(trim(row.substr(at, next - at)));
    return out;
}

/// The body rows of the table in PARTICULA_SOURCE_DIR/`path` whose header line starts with
/// `header`; empty if there is none.
inline std::vector<std::vector<std::string>> table(const std::string &path,
                                                   const std::string &header) {
    std::ifstream in(std::string(PARTICULA_SOURCE_DIR) + "/" + path);
    std::vector<std::vector<std::string>> rows;
    std::string line;
    bool inside = false;
    while (std::getline(in, line)) {
        if (!inside && line.rfind(header, 0) == 0) {
            inside = true;
            std::getline(in, line); // the |---| line
            continue;
        }
        if (inside && line.rfind("|", 0) != 0) break;
        if (inside) rows.push_back(cells(line));
    }
    return rows;
}

/// `text` without the backticks around it.
inline std::string code(const std::string &text) {
    if (text.size() >= 2 && text.front() == '`' && text.back() == '`')
        return text.substr(1, text.size() - 2);
    return text;
}

} // namespace particula::docs_test
