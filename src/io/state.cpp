// Records of a run's state; see state.hpp.  A record is: the name's length (4 bytes), the name,
// the element size (4 bytes), the element count (8 bytes) and the elements' bytes.
#include "particula/io/state.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include <fmt/format.h>

#include "particula/core/error.hpp"

namespace particula::io {

namespace {

template <class T>
void append(std::string &out, T v) {
    out.append(reinterpret_cast<const char *>(&v), sizeof v);
}

} // namespace

void StateWriter::record(std::string_view name, std::size_t element, std::size_t count,
                         const void *data) {
    append(m_bytes, std::uint32_t(name.size()));
    m_bytes.append(name);
    append(m_bytes, std::uint32_t(element));
    append(m_bytes, std::uint64_t(count));
    if (count > 0) m_bytes.append(static_cast<const char *>(data), element * count);
}

void StateReader::fail(const std::string &what) const {
    throw InputError(fmt::format("{}: {}", m_source, what));
}

void StateReader::wrong_size(std::string_view name, std::size_t expected) const {
    fail(fmt::format("record '{}' does not hold the {} values of this case", name, expected));
}

bool StateReader::next_is(std::string_view name) const {
    std::uint32_t size = 0;
    if (m_bytes.size() - m_pos < sizeof size) return false;
    std::memcpy(&size, m_bytes.data() + m_pos, sizeof size);
    return m_bytes.size() - m_pos - sizeof size >= size &&
           m_bytes.substr(m_pos + sizeof size, size) == name;
}

void StateReader::expect_end() const {
    if (!at_end())
        fail(fmt::format("{} bytes left after the last record: written by another version?",
                         m_bytes.size() - m_pos));
}

std::string_view StateReader::record(std::string_view name, std::size_t element, bool single) {
    auto take = [&](std::size_t n) {
        if (m_bytes.size() - m_pos < n)
            fail(fmt::format("the state ends inside record '{}' (truncated?)", name));
        const std::string_view s = m_bytes.substr(m_pos, n);
        m_pos += n;
        return s;
    };
    auto number = [&]<class T>(T) {
        T v;
        std::memcpy(&v, take(sizeof v).data(), sizeof v);
        return v;
    };
    const auto name_size = number(std::uint32_t{});
    const std::string_view found = take(name_size);
    if (found != name)
        fail(fmt::format("expected the record '{}', found '{}': written by another version?", name,
                         found));
    const auto size = number(std::uint32_t{});
    const auto count = number(std::uint64_t{});
    if (size != element || (single && count != 1))
        fail(fmt::format("record '{}' holds {} values of {} bytes, expected {} of {}", name, count,
                         size, single ? "1" : "any number", element));
    if (count > (m_bytes.size() - m_pos) / std::max<std::size_t>(element, 1))
        fail(fmt::format("the state ends inside record '{}' (truncated?)", name));
    return take(std::size_t(count) * element);
}

std::uint64_t checksum(std::string_view bytes) {
    // FNV-1a over 8-byte words (then the last bytes one by one): eight times fewer multiplies.
    constexpr std::uint64_t prime = 1099511628211ull;
    std::uint64_t h = 14695981039346656037ull;
    std::size_t i = 0;
    for (; i + 8 <= bytes.size(); i += 8) {
        std::uint64_t w;
        std::memcpy(&w, bytes.data() + i, 8);
        h = (h ^ w) * prime;
    }
    for (; i < bytes.size(); ++i) h = (h ^ static_cast<unsigned char>(bytes[i])) * prime;
    return h;
}

} // namespace particula::io
