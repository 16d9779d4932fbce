// Progress lines and the run log (see progress.hpp).
#include "app/progress.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

#include "app/units.hpp"
#include "mdem/input_error.hpp"

namespace mdem::app {

bool progress_wanted(bool quiet) { return !quiet && isatty(fileno(stderr)) != 0; }

namespace {
int eta_seconds(const solver::Progress& p) {
  const double left = p.steps_per_second > 0 ? static_cast<double>(p.total_steps - p.step) / p.steps_per_second : 0.0;
  return static_cast<int>(std::lround(std::min(left, 1e9)));
}
}  // namespace

void print_progress(const solver::Progress& p) {
  const int eta = eta_seconds(p);
  std::fprintf(stderr, "\r  step %lld/%lld  t = %.4f/%.4f s  %.0f steps/s  ETA %d:%02d  cracks %lld   ",
               static_cast<long long>(p.step), static_cast<long long>(p.total_steps), p.time, p.end_time,
               p.steps_per_second, eta / 60, eta % 60, static_cast<long long>(p.cracks));
  std::fflush(stderr);
}

void end_progress_line() { std::fprintf(stderr, "\n"); }

std::string progress_line(const solver::Progress& p) {
  const int eta = eta_seconds(p);
  char buf[256];
  std::snprintf(buf, sizeof buf, "step %lld/%lld (%.1f%%), t = %.4g/%.4g s, %.3g steps/s, ETA %d:%02d:%02d, cracks %lld",
                static_cast<long long>(p.step), static_cast<long long>(p.total_steps),
                p.total_steps > 0 ? 100.0 * static_cast<double>(p.step) / static_cast<double>(p.total_steps) : 0.0,
                p.time, p.end_time, p.steps_per_second, eta / 3600, eta / 60 % 60, eta % 60,
                static_cast<long long>(p.cracks));
  return buf;
}

double parse_progress_every(const std::string& text) {
  if (text == "off" || text == "0") return 0.0;
  const auto bad = [&] {
    return InputError("--progress-every: expected a wall time of at least 1 s (30s, 2min, 1h) or off, got \"" + text + "\"");
  };
  double seconds = 0.0;
  try {
    seconds = wall_seconds(text);
  } catch (const UnitError&) {
    throw bad();
  }
  if (!std::isfinite(seconds) || seconds < 1.0 || seconds > 1e7) throw bad();
  return seconds;
}

// Forwards to the stream's own buffer and keeps a copy for the log.
class RunLog::Tee : public std::streambuf {
 public:
  Tee(std::streambuf* to, RunLog& log) : to_(to), log_(log) {}

 protected:
  int overflow(int c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    const char ch = static_cast<char>(c);
    log_.keep(&ch, 1);
    return to_->sputc(ch);
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    log_.keep(s, n);
    return to_->sputn(s, n);
  }
  int sync() override { return to_->pubsync(); }

 private:
  std::streambuf* to_;
  RunLog& log_;
};

RunLog::RunLog() {
  old_out_ = std::cout.rdbuf();
  old_err_ = std::cerr.rdbuf();
  out_ = std::make_unique<Tee>(old_out_, *this);
  err_ = std::make_unique<Tee>(old_err_, *this);
  std::cout.rdbuf(out_.get());
  std::cerr.rdbuf(err_.get());
}

RunLog::~RunLog() {
  std::cout.rdbuf(old_out_);
  std::cerr.rdbuf(old_err_);
  if (file_.is_open()) file_.flush();
}

void RunLog::keep(const char* s, std::streamsize n) {
  if (file_.is_open()) {
    file_.write(s, n);
    if (n > 0 && s[n - 1] == '\n') file_.flush();
  } else {
    kept_.append(s, static_cast<std::size_t>(n));
  }
}

bool RunLog::open(const std::string& path, bool append) {
  file_.open(path, append ? std::ios::app : std::ios::trunc);
  if (!file_) return false;
  path_ = path;
  file_ << kept_;
  file_.flush();
  kept_.clear();
  return true;
}

void RunLog::line(const std::string& text) {
  const std::string l = text + "\n";
  keep(l.data(), static_cast<std::streamsize>(l.size()));
}

}  // namespace mdem::app
