#include "particula/run/progress.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <system_error>

#include <fmt/format.h>
#include <unistd.h>

namespace particula::run {

std::string format_duration(double s) {
    if (!(s < 1e12)) return "more than 30000 years"; // also NaN: no integer conversion overflows
    if (s < 60) return fmt::format("{:.1f} s", s);
    const auto whole = static_cast<std::int64_t>(s);
    if (s < 3600) return fmt::format("{} min {:02} s", whole / 60, whole % 60);
    return fmt::format("{} h {:02} min", whole / 3600, (whole % 3600) / 60);
}

Progress::Progress(std::string label, Real t_start, Real t_end, bool enabled)
    : m_label(std::move(label)), m_t0(t_start), m_t1(t_end), m_enabled(enabled),
      m_tty(isatty(STDERR_FILENO) != 0), m_start(std::chrono::steady_clock::now()),
      m_last(m_start) {}

void Progress::update(Real t, std::size_t steps) {
    if (!m_enabled) return;
    const auto now = std::chrono::steady_clock::now();
    const auto interval = m_tty ? std::chrono::milliseconds(100) : std::chrono::milliseconds(5000);
    if (now - m_last < interval) return;
    m_last = now;
    draw(t, steps, false);
}

void Progress::finish(Real t, std::size_t steps) {
    if (!m_enabled) return;
    draw(t, steps, true);
}

void Progress::draw(Real t, std::size_t steps, bool final) {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    const double frac =
        m_t1 > m_t0 ? std::clamp(double((t - m_t0) / (m_t1 - m_t0)), 0.0, 1.0) : 1.0;
    const std::string eta =
        frac > 0 && !final ? format_duration(elapsed * (1 - frac) / frac) : std::string("-");
    const std::string status = fmt::format("t = {:.6g} / {:.6g}  step {}  elapsed {}  ETA {}", t,
                                           m_t1, steps, format_duration(elapsed), eta);
    try {
        print(frac, status, final);
    } catch (const std::system_error &) {
        // stderr is gone (a closed pipe): the run goes on, and a progress line is not worth
        // stopping it for.
    }
}

void Progress::print(double frac, const std::string &status, bool final) const {
    if (m_tty) {
        constexpr int width = 30;
        const int filled = int(frac * width);
        fmt::print(stderr, "\r\033[K{} [{}{}] {:3.0f}%  {}", m_label, std::string(filled, '='),
                   std::string(width - filled, ' '), 100 * frac, status);
        if (final) fmt::print(stderr, "\n");
    } else {
        fmt::print(stderr, "{}: {:3.0f}%  {}\n", m_label, 100 * frac, status);
    }
    std::fflush(stderr);
}

} // namespace particula::run
