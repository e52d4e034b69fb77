// Reading the tokens of an expression and reporting where it goes wrong.
#include "lexer.hpp"

#include <charconv>
#include <system_error>

#include <fmt/format.h>

#include "particula/expr/expression.hpp"

namespace particula::expr::detail {

bool Lexer::at_number() const {
    const char c = m_text[m_pos];
    return is_digit(c) || (c == '.' && m_pos + 1 < m_text.size() && is_digit(m_text[m_pos + 1]));
}

void Lexer::skip_space() {
    while (m_pos < m_text.size() && (m_text[m_pos] == ' ' || m_text[m_pos] == '\t' ||
                                     m_text[m_pos] == '\n' || m_text[m_pos] == '\r'))
        ++m_pos;
}

bool Lexer::accept(std::string_view token) {
    skip_space();
    if (m_text.substr(m_pos, token.size()) != token) return false;
    if (token.size() == 1 && m_pos + 1 < m_text.size()) {
        const char next = m_text[m_pos + 1];
        if ((token == "<" || token == ">" || token == "!") && next == '=') return false;
        if (token == "*" && next == '*') return false;
    }
    m_pos += token.size();
    return true;
}

void Lexer::expect(std::string_view token) {
    if (!accept(token)) fail_at(m_pos, fmt::format("expected '{}' but found {}", token, found()));
}

Real Lexer::number() {
    const std::size_t start = m_pos;
    while (m_pos < m_text.size() && is_digit(m_text[m_pos])) ++m_pos;
    if (m_pos < m_text.size() && m_text[m_pos] == '.') {
        ++m_pos;
        while (m_pos < m_text.size() && is_digit(m_text[m_pos])) ++m_pos;
    }
    if (m_pos < m_text.size() && (m_text[m_pos] == 'e' || m_text[m_pos] == 'E')) {
        std::size_t p = m_pos + 1;
        if (p < m_text.size() && (m_text[p] == '+' || m_text[p] == '-')) ++p;
        if (p < m_text.size() && is_digit(m_text[p])) {
            while (p < m_text.size() && is_digit(m_text[p])) ++p;
            m_pos = p;
        } else {
            fail_at(m_pos, "expected the digits of an exponent after 'e'");
        }
    }
    if (m_pos < m_text.size() && is_name_start(m_text[m_pos]))
        fail_at(m_pos,
                fmt::format("unexpected {} after a number (write '*' to multiply)", found()));
    Real v = 0.0;
    const char *first = m_text.data() + start;
    const char *last = m_text.data() + m_pos;
    const auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec == std::errc::result_out_of_range)
        fail_at(start,
                fmt::format("number '{}' is out of range", m_text.substr(start, m_pos - start)));
    if (ec != std::errc() || ptr != last)
        fail_at(start, fmt::format("bad number '{}'", m_text.substr(start, m_pos - start)));
    return v;
}

std::string Lexer::name() {
    const std::size_t start = m_pos;
    while (m_pos < m_text.size() && is_name_char(m_text[m_pos])) ++m_pos;
    return std::string(m_text.substr(start, m_pos - start));
}

std::string Lexer::found() const {
    if (m_pos >= m_text.size()) return "the end of the expression";
    std::size_t end = m_pos + 1;
    auto byte = [&](std::size_t i) { return static_cast<unsigned char>(m_text[i]); };
    if (is_name_char(m_text[m_pos]) || m_text[m_pos] == '.')
        while (end < m_text.size() && (is_name_char(m_text[end]) || m_text[end] == '.')) ++end;
    else if (byte(m_pos) >= 0xC0) // the whole UTF-8 character, not its first byte
        while (end < m_text.size() && (byte(end) & 0xC0) == 0x80) ++end;
    return fmt::format("'{}'", m_text.substr(m_pos, end - m_pos));
}

std::string Lexer::hint() const {
    // '&', '|' and '=' alone are common slips for the C operators.
    if (m_pos >= m_text.size()) return "";
    const char c = m_text[m_pos];
    if (c == '&' || c == '|' || c == '=') return fmt::format(" (did you mean '{}{}'?)", c, c);
    return "";
}

void Lexer::fail_at(std::size_t pos, const std::string &what) const {
    throw ExpressionError(fmt::format("in \"{}\": at column {}: {}", m_text, pos + 1, what));
}

} // namespace particula::expr::detail
