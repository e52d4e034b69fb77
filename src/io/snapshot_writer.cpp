#include "particula/io/snapshot_writer.hpp"

#include <fmt/format.h>

namespace particula::io {

namespace {

class SimpleWriter final : public SnapshotWriter {
public:
    explicit SimpleWriter(std::function<void(std::size_t, const Snapshot &)> write)
        : m_write(std::move(write)) {}
    void write(std::size_t index, const Snapshot &s) override { m_write(index, s); }

private:
    std::function<void(std::size_t, const Snapshot &)> m_write;
};

} // namespace

std::unique_ptr<SnapshotWriter>
simple_writer(std::function<void(std::size_t index, const Snapshot &s)> write) {
    return std::make_unique<SimpleWriter>(std::move(write));
}

std::string snapshot_stem(std::size_t index) { return fmt::format("snapshot_{:04}", index); }

} // namespace particula::io
