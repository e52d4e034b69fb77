#pragma once
// The characters of an expression: blanks, operator tokens, numbers and names, read left to
// right by a cursor that also writes the error messages, which point at a column.
#include <cstddef>
#include <string>
#include <string_view>

#include "particula/core/types.hpp"

namespace particula::expr::detail {

inline bool is_name_start(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
inline bool is_name_char(char c) { return is_name_start(c) || (c >= '0' && c <= '9'); }
inline bool is_digit(char c) { return c >= '0' && c <= '9'; }

class Lexer {
public:
    explicit Lexer(std::string_view text) : m_text(text) {}

    std::size_t pos() const { return m_pos; }
    bool at_end() const { return m_pos == m_text.size(); }
    /// The next character (not at the end).
    char peek() const { return m_text[m_pos]; }
    /// A number starts here: a digit, or '.' and a digit.
    bool at_number() const;

    void skip_space();
    /// Consume `token` (after blanks) if it is next; "<" does not match the start of "<=".
    bool accept(std::string_view token);
    void expect(std::string_view token);

    /// The number that starts here (1, 1.5, 1e-3, .5).
    Real number();
    /// The name that starts here.
    std::string name();

    /// The token at the cursor, quoted, for messages ("'foo'", "the end of the expression").
    std::string found() const;
    /// A suggestion for a common slip at the cursor ("&" for "&&"), or "".
    std::string hint() const;

    [[noreturn]] void fail_at(std::size_t pos, const std::string &what) const;

private:
    std::string_view m_text;
    std::size_t m_pos = 0;
};

} // namespace particula::expr::detail
