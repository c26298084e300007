#include "io/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace isph {

ProgressLine::ProgressLine(double end_time, bool enabled)
    : end_(end_time),
      enabled_(enabled),
      tty_(enabled && ::isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void ProgressLine::update(double t, std::int64_t step, double dt, std::int64_t ksp_iterations, bool force) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since_last = std::chrono::duration<double>(now - last_).count();
  if (!force && since_last < (tty_ ? 0.25 : 5.0)) return;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double fraction = end_ > 0.0 ? t / end_ : 1.0;
  const double eta = fraction > 0.0 ? wall * (1.0 - fraction) / fraction : 0.0;
  std::fprintf(stderr, "%st = %.4f s (%5.1f%%)  step %lld  dt %.3e  ksp %lld  wall %.1f s  eta %.1f s%s",
               tty_ ? "\r\033[K" : "", t, 100.0 * fraction, static_cast<long long>(step), dt,
               static_cast<long long>(ksp_iterations), wall, eta, tty_ ? "" : "\n");
  std::fflush(stderr);
}

void ProgressLine::finish(double t, std::int64_t step, double dt, std::int64_t ksp_iterations) {
  if (!enabled_) return;
  update(t, step, dt, ksp_iterations, true);
  if (tty_) std::fputc('\n', stderr);
}

}  // namespace isph
