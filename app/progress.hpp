// What a run says while it runs: one status line on a terminal; a full line every
// --progress-every seconds (default 30 s) when stderr is not a terminal (nohup, a batch
// scheduler); and NAME.log beside run.h5 with the command line, version, everything the run
// printed, progress lines and the result (RunLog).
#pragma once
#include <cstdio>
#include <fstream>
#include <memory>
#include <streambuf>
#include <string>

#include "solver/run.hpp"

namespace mdem::app {

// True when stderr is a terminal and the user did not ask for quiet.
bool progress_wanted(bool quiet);
void print_progress(const solver::Progress& p);
void end_progress_line();
// "step 1200/18769 (6.4%), t = 0.0032/0.05 s, 1.6e+03 steps/s, ETA 0:11, cracks 0": the line a
// batch run prints and the log keeps.
std::string progress_line(const solver::Progress& p);
// --progress-every: "30s", "2min", "1h" or "off" (0); at least 1 s. Anything else is an InputError.
double parse_progress_every(const std::string& text);

// While it lives, everything written to std::cout and std::cerr is also kept for the log: in
// memory until open() (so that a run refused for bad input leaves no log), then in the file.
class RunLog {
 public:
  RunLog();
  ~RunLog();
  RunLog(const RunLog&) = delete;
  RunLog& operator=(const RunLog&) = delete;
  // Opens (append: adds to) the log file and writes what was kept so far; false if it cannot.
  bool open(const std::string& path, bool append);
  // A line for the log only (not on the screen).
  void line(const std::string& text);
  const std::string& path() const { return path_; }

 private:
  class Tee;
  void keep(const char* s, std::streamsize n);
  std::string kept_, path_;
  std::ofstream file_;
  std::unique_ptr<Tee> out_, err_;
  std::streambuf* old_out_ = nullptr;
  std::streambuf* old_err_ = nullptr;
};

}  // namespace mdem::app
