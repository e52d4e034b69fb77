#pragma once
// Progress of a long run on stderr: a redrawn bar on a terminal, otherwise a status line every
// few seconds (for logs and batch jobs).
#include <chrono>
#include <cstddef>
#include <string>

#include "particula/core/types.hpp"

namespace particula::run {

class Progress {
public:
    /// `enabled` false prints nothing; `label` names the run in each line.
    Progress(std::string label, Real t_start, Real t_end, bool enabled);
    void update(Real t, std::size_t steps);
    void finish(Real t, std::size_t steps);

private:
    void draw(Real t, std::size_t steps, bool final);
    void print(double frac, const std::string &status, bool final) const;

    std::string m_label;
    Real m_t0, m_t1;
    bool m_enabled;
    bool m_tty;
    std::chrono::steady_clock::time_point m_start, m_last;
};

/// "1.5 s", "3 min 20 s", "2 h 05 min".
std::string format_duration(double seconds);

} // namespace particula::run
