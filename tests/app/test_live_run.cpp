// A running run can be looked at (docs/output.md, "Looking at a running run"): while `mdem run`
// writes NAME.partial, h5py opens it in SWMR mode and sees it grow, across the checkpoints that
// close and reopen it; an ordinary open is refused with HDF5's "already open for write"; what the
// reader saw is what the finished file holds, and the run ends as usual. The reader is
// tests/app/live_reader.py (python3 with Debian's python3-h5py; skipped without it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "h5/file.hpp"
#include "scratch_dir.hpp"

namespace {

const std::string kReader = std::string(MDEM_TEST_DATA) + "/../app/live_reader.py";

// `python3` when it imports h5py, else Debian's own (a pyenv or venv python3 on PATH may lack it).
std::string python_with_h5py() {
  for (const std::string py : {"python3", "/usr/bin/python3"})
    if (std::system((py + " -c 'import h5py' >/dev/null 2>&1").c_str()) == 0) return py;
  return "";
}

void replace(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

// The line of the reader's output that starts with `key`, its words after the key.
std::vector<std::string> line(const std::string& out, const std::string& key) {
  std::istringstream in(out);
  for (std::string l; std::getline(in, l);) {
    std::istringstream words(l);
    std::string first;
    words >> first;
    if (first != key) continue;
    std::vector<std::string> rest;
    for (std::string w; words >> w;) rest.push_back(w);
    return rest;
  }
  return {};
}

std::vector<double> numbers(const std::string& out, const std::string& key) {
  std::vector<double> v;
  for (const std::string& w : line(out, key)) v.push_back(std::strtod(w.c_str(), nullptr));  // repr: exact
  return v;
}

int status_in(const std::filesystem::path& p) {
  const std::string s = mdem::test::read_text(p);
  return s.empty() ? -1 : std::atoi(s.c_str());
}

}  // namespace

TEST(LiveRun, SwmrReaderSeesTheRunGrowAndTheFinishedFileHoldsWhatItSaw) {
  const std::string py = python_with_h5py();
  if (py.empty()) GTEST_SKIP() << "python3 with h5py is not installed (Debian: apt-get install python3-h5py)";
  const mdem::test::ScratchDir dir;
  // tests/data/block-inline.yaml compressed ten times slower for 100 times longer: ~90 000 steps,
  // 3 s or so on one core, a frame every ~2 250 steps and a checkpoint every 20 000: the reader,
  // which waits for 10 frames more, stays open across at least one checkpoint's close and reopen.
  std::string text = mdem::test::read_text(std::filesystem::path(MDEM_TEST_DATA) / "block-inline.yaml");
  replace(text, "velocity: 0.5 m/s", "velocity: 0.05 m/s");
  replace(text, "duration: 0.4 ms", "duration: 40 ms");
  replace(text, "frames_every: 0.1 ms, series_every: 10 us", "frames_every: 1 ms, series_every: 20 us");
  std::ofstream(dir / "live.yaml") << text;
  // mdem in the background; the reader polls for the file (60 s at most: the run takes seconds).
  const std::string cmd = "cd '" + dir.path().string() + "' && { '" + MDEM_BINARY +
                          "' run live.yaml -o run.h5 -q --threads 1 --checkpoint-every 20000 >mdem.log 2>&1 & pid=$!; " +
                          py + " '" + kReader + "' run.h5.partial 60 10 >reader.out 2>reader.err; echo $? >reader.status; " +
                          "wait $pid; echo $? >mdem.status; }";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::string out = mdem::test::read_text(dir / "reader.out");
  const std::string why = mdem::test::read_text(dir / "reader.err") + "\nmdem: " + mdem::test::read_text(dir / "mdem.log");
  EXPECT_EQ(status_in(dir / "mdem.status"), 0) << why;
  ASSERT_EQ(status_in(dir / "reader.status"), 0) << why;  // both reads made, every value finite

  const std::vector<double> rows = numbers(out, "rows"), frames = numbers(out, "frames");
  ASSERT_EQ(rows.size(), 2u) << out;
  ASSERT_EQ(frames.size(), 2u) << out;
  EXPECT_GT(rows[0], 0);
  EXPECT_GT(rows[1], rows[0]) << "the second read saw no new series rows";
  EXPECT_GE(frames[1], frames[0] + 10) << out;
  // Without swmr=True HDF5 refuses the file, as docs/output.md quotes (but for the moments a
  // checkpoint has it closed: the reader tries three times).
  const std::vector<std::string> plain = line(out, "plain_open");
  std::string plain_text;
  for (const auto& w : plain) plain_text += w + " ";
  EXPECT_NE(plain_text.find("file is already open for write"), std::string::npos) << plain_text;

  // The finished file is an ordinary one (plain open) and starts with exactly what the reader saw.
  const mdem::h5::File f((dir / "run.h5").string(), mdem::h5::File::Mode::read);
  EXPECT_EQ(f.attr_string("/meta", "status").value_or(""), "finished");
  EXPECT_FALSE(std::filesystem::exists(dir / "run.h5.partial"));
  const std::vector<double> time = f.read<double>("/series/time"), force = f.read<double>("/series/platen_force");
  const std::vector<double> seen_time = numbers(out, "series_time"), seen_force = numbers(out, "platen_force");
  ASSERT_EQ(seen_time.size(), static_cast<std::size_t>(rows[1]));
  ASSERT_EQ(seen_force.size(), seen_time.size());
  ASSERT_GT(time.size(), seen_time.size());
  EXPECT_EQ(std::vector<double>(time.begin(), time.begin() + seen_time.size()), seen_time);
  EXPECT_EQ(std::vector<double>(force.begin(), force.begin() + seen_force.size()), seen_force);
  EXPECT_GT(std::abs(seen_force.back()), 0.0) << "the platens had not pushed yet: a weak comparison";
  const std::vector<double> position0 = f.read_block<double>("/frames/position", {0, 0, 0}, {1, f.dims("/frames/position")[1], 2});
  EXPECT_EQ(numbers(out, "position0"), position0);
}
