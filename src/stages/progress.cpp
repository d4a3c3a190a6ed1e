#include "stages/progress.h"

#include <cstdio>
#include <unistd.h>

#include <utility>

namespace tetfront::stages {

Progress::Progress(bool enabled, std::function<bool()> should_stop,
                   std::function<bool()> out_of_time)
    : enabled_(enabled && isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()),
      last_(start_),
      last_poll_(start_),
      should_stop_(std::move(should_stop)),
      out_of_time_check_(std::move(out_of_time)) {}

bool Progress::poll() {
  last_poll_ = std::chrono::steady_clock::now();
  if (stopped()) return true;
  cancelled_ = should_stop_ && should_stop_();
  out_of_time_ = !cancelled_ && out_of_time_check_ && out_of_time_check_();
  return stopped();
}

void Progress::tick() {
  // Every 256 events: cheap, and prompt enough; after a second: one event
  // (a base face) can take seconds.
  if (++events_ % 256 == 0 ||
      std::chrono::steady_clock::now() - last_poll_ >= std::chrono::seconds(1))
    poll();
}

Progress::~Progress() {
  if (shown_) std::fputs("\r\033[K", stderr);
}

namespace {

std::string restart_prefix(int restart) {
  return restart > 0 ? "restart " + std::to_string(restart) + ": " : "";
}

}  // namespace

std::string stage_line(int restart, int stage, int level, int loop, std::size_t tets,
                       std::size_t front, double tets_per_second) {
  char text[160];
  std::snprintf(text, sizeof text, "stage %d level %d loop %d: %zu tets, front %zu, %.0f tets/s",
                stage, level, loop, tets, front, tets_per_second);
  return restart_prefix(restart) + text;
}

std::string fallback_line(int restart, int round, std::size_t tets, std::size_t front) {
  char text[160];
  std::snprintf(text, sizeof text, "fallback round %d: %zu tets, front %zu", round, tets, front);
  return restart_prefix(restart) + text;
}

std::string optimizing_line(int sweep, int max_sweeps, std::size_t tets) {
  char text[160];
  std::snprintf(text, sizeof text, "optimisation sweep %d of at most %d: %zu tets generated",
                sweep, max_sweeps, tets);
  return text;
}

void Progress::set_restart(int restart) {
  restart_ = restart;
  start_ = std::chrono::steady_clock::now();
}

void Progress::show(const std::string& line) {
  std::fprintf(stderr, "\r\033[K%s", line.c_str());
  shown_ = true;
}

void Progress::update(int stage, int level, int loop, std::size_t tets, std::size_t front) {
  tick();
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(200)) return;
  last_ = now;
  const double seconds = std::chrono::duration<double>(now - start_).count();
  show(stage_line(restart_, stage, level, loop, tets, front, seconds > 0 ? tets / seconds : 0.0));
}

void Progress::fallback(int round, std::size_t tets, std::size_t front) {
  if (!enabled_) return;
  last_ = std::chrono::steady_clock::now();
  show(fallback_line(restart_, round, tets, front));
}

void Progress::optimizing(int sweep, int max_sweeps, std::size_t tets) {
  if (!enabled_) return;
  last_ = std::chrono::steady_clock::now();
  show(optimizing_line(sweep, max_sweeps, tets));
}

}  // namespace tetfront::stages
