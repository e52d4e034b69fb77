#pragma once
// The state of a run as bytes, for checkpoints: a sequence of named records, each holding the
// raw bytes of one value or array (doubles as their bits), so that a state read back is the
// state written, bit for bit.  The reader checks every record's name and element size against
// what it expects, so that a checkpoint of another layout is refused rather than misread.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace particula::io {

class StateWriter {
public:
    StateWriter() = default;
    /// Writes into `buffer`, emptied first: its memory is reused (a state written again and
    /// again, as the run's in-memory copy, then costs no new allocation).
    explicit StateWriter(std::string buffer) : m_bytes(std::move(buffer)) { m_bytes.clear(); }
    /// One value of a trivially copyable type (numbers, enums, plain structs).
    template <class T>
    void value(std::string_view name, const T &v) {
        static_assert(std::is_trivially_copyable_v<T>);
        record(name, sizeof(T), 1, &v);
    }
    /// An array of trivially copyable values.
    template <class T>
    void array(std::string_view name, std::span<const T> v) {
        static_assert(std::is_trivially_copyable_v<T>);
        record(name, sizeof(T), v.size(), v.data());
    }
    template <class T>
    void array(std::string_view name, const std::vector<T> &v) {
        array(name, std::span<const T>(v.data(), v.size()));
    }
    void text(std::string_view name, std::string_view s) { record(name, 1, s.size(), s.data()); }

    const std::string &bytes() const { return m_bytes; }
    /// The bytes, moved out (the writer is empty after it).
    std::string take() { return std::move(m_bytes); }

private:
    void record(std::string_view name, std::size_t element, std::size_t count, const void *data);
    std::string m_bytes;
};

class StateReader {
public:
    /// Reads `bytes` (which must outlive the reader); `source` names them in errors.
    StateReader(std::string_view bytes, std::string source)
        : m_bytes(bytes), m_source(std::move(source)) {}

    template <class T>
    T value(std::string_view name) {
        static_assert(std::is_trivially_copyable_v<T>);
        const std::string_view data = record(name, sizeof(T), true);
        T v;
        std::memcpy(static_cast<void *>(&v), data.data(), sizeof(T));
        return v;
    }
    static constexpr std::size_t any_size = static_cast<std::size_t>(-1);
    /// Replaces the contents of `out` (a std::vector or a class derived from one); with
    /// `expected`, refuses an array of another length.
    template <class T>
    void array_into(std::string_view name, std::vector<T> &out, std::size_t expected = any_size) {
        static_assert(std::is_trivially_copyable_v<T>);
        const std::string_view data = record(name, sizeof(T), false);
        if (expected != any_size && data.size() / sizeof(T) != expected) wrong_size(name, expected);
        out.resize(data.size() / sizeof(T));
        if (!data.empty()) std::memcpy(static_cast<void *>(out.data()), data.data(), data.size());
    }
    template <class T>
    std::vector<T> array(std::string_view name) {
        std::vector<T> out;
        array_into(name, out);
        return out;
    }
    std::string text(std::string_view name) { return std::string(record(name, 1, false)); }

    /// Whether the next record is named `name` (false at the end).
    bool next_is(std::string_view name) const;
    /// Whether every record has been read.
    bool at_end() const { return m_pos == m_bytes.size(); }
    /// Throws InputError unless every record has been read (a layout that holds more).
    void expect_end() const;

private:
    std::string_view record(std::string_view name, std::size_t element, bool single);
    [[noreturn]] void fail(const std::string &what) const;
    [[noreturn]] void wrong_size(std::string_view name, std::size_t expected) const;
    std::string_view m_bytes;
    std::string m_source;
    std::size_t m_pos = 0;
};

/// A 64-bit FNV-1a hash (over 8-byte words): the checksum of a checkpoint's contents.
std::uint64_t checksum(std::string_view bytes);

} // namespace particula::io
