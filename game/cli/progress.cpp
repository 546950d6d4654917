// Progress lines on stderr.
#include "progress.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

namespace cli {

namespace {

// A terminal is redrawn five times a second; a log gets a line every ten seconds.
constexpr auto kTerminalPeriod = std::chrono::milliseconds(200);
constexpr auto kLogPeriod = std::chrono::seconds(10);
constexpr auto kQuiet = std::chrono::seconds(1);

}  // namespace

Progress::Progress(std::string what, std::size_t total, std::string unit, std::size_t already)
    : m_what(std::move(what)),
      m_total(total),
      m_unit(std::move(unit)),
      m_already(already),
      m_terminal(::isatty(STDERR_FILENO) != 0),
      m_start(Clock::now()),
      m_next(m_start + (m_terminal ? kQuiet : kLogPeriod)) {}

Progress::~Progress() { Done(); }

void Progress::Update(std::size_t done) {
  const Clock::time_point now = Clock::now();
  if (now < m_next) return;
  m_next = now + (m_terminal ? kTerminalPeriod : kLogPeriod);
  const double seconds = std::chrono::duration<double>(now - m_start).count();
  const double rate = static_cast<double>(done - std::min(done, m_already)) / seconds;
  const double left = rate > 0 ? static_cast<double>(m_total - done) / rate : 0.0;
  const double fraction = m_total ? static_cast<double>(done) / static_cast<double>(m_total) : 1.0;
  char rateText[64] = "";
  if (!m_unit.empty())
    std::snprintf(rateText, sizeof rateText, ", %.3g %s/s", rate, m_unit.c_str());
  if (m_terminal) {
    // A bar of 24 cells, then the numbers, redrawn over itself.
    constexpr int kCells = 24;
    const int full = static_cast<int>(fraction * kCells);
    std::string bar(static_cast<std::size_t>(full), '#');
    bar.resize(kCells, '.');
    std::fprintf(stderr, "\r%s [%s] %zu/%zu%s, %.0f s so far, about %.0f s left\033[K",
                 m_what.c_str(), bar.c_str(), done, m_total, rateText, seconds, left);
  } else {
    std::fprintf(stderr, "%s: %zu/%zu (%.0f%%)%s, %.0f s so far, about %.0f s left\n",
                 m_what.c_str(), done, m_total, 100.0 * fraction, rateText, seconds, left);
  }
  std::fflush(stderr);
  m_shown = true;
}

void Progress::Done() {
  if (m_shown && m_terminal) std::fputc('\n', stderr);
  m_shown = false;
}

}  // namespace cli
