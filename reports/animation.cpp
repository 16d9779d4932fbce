// Crack progression as a GIF: springs panels of the frames, joined by ffmpeg when it is on PATH.
#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "reports/report_parts.hpp"

extern char** environ;

namespace mdem::reports {

std::string find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::istringstream in(path);
  std::string dir;
  while (std::getline(in, dir, ':')) {
    const std::filesystem::path candidate = std::filesystem::path(dir.empty() ? std::string(".") : dir) / program;
    if (::access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate)) return candidate.string();
  }
  return {};
}

namespace {

// Runs argv[0] with the arguments, stdin from /dev/null, stdout and stderr to `log`.
// Returns the exit status (or -1 when it could not start).
int run_program(const std::vector<std::string>& argv, const std::string& log) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0].c_str(), &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

std::string first_line(const std::string& file) {
  std::ifstream in(file);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;  // ffmpeg puts the reason last
  return last;
}

}  // namespace

std::string make_animation(const RunFile& run, const View& view, const std::string& figdir, const std::string& prefix,
                           std::string& note) {
  const std::string ffmpeg = find_on_path("ffmpeg");
  if (ffmpeg.empty()) {
    note = "Animation skipped: ffmpeg is not on PATH (install the Debian package ffmpeg for a crack-progression GIF).";
    return {};
  }
  const std::size_t F = run.frame_count();
  if (F < 2) {
    note = "Animation skipped: fewer than two frames.";
    return {};
  }
  namespace fs = std::filesystem;
  const fs::path frames = fs::path(figdir) / (prefix + "anim_frames");
  fs::remove_all(frames);
  fs::create_directories(frames);
  const std::size_t count = std::min<std::size_t>(F, 200);
  const double M = static_cast<double>(run.bond_count());
  PanelScales none;
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t f = count > 1 ? k * (F - 1) / (count - 1) : 0;
    const FrameData d = load_frame(run, f, false);
    std::size_t broken = 0;
    for (uint8_t s : d.bond_state) broken += s != 0;
    char caption[128], name[32];
    std::snprintf(caption, sizeof caption, "t = %.4g s   broken %zu (%.3g %%)", d.time, broken, M > 0 ? 100 * broken / M : 0.0);
    std::snprintf(name, sizeof name, "frame_%04zu.png", k);
    write_panel_png((frames / name).string(), run, d, Panel::springs, view, none, caption);
  }
  const std::string gif = prefix + "cracks.gif";
  const std::string log = (frames / "ffmpeg.log").string();
  // Even dimensions and a palette fitted to the frames keep the GIF sharp and small.
  const int rc = run_program({ffmpeg, "-nostdin", "-y", "-loglevel", "error", "-framerate", "10", "-i",
                              (frames / "frame_%04d.png").string(), "-vf",
                              "split[a][b];[a]palettegen=max_colors=64[p];[b][p]paletteuse", "-loop", "0",
                              (fs::path(figdir) / gif).string()},
                             log);
  const std::string reason = rc == 0 ? "" : first_line(log);
  fs::remove_all(frames);
  if (rc != 0 || !fs::exists(fs::path(figdir) / gif)) {
    note = "Animation skipped: ffmpeg failed (exit status " + std::to_string(rc) + (reason.empty() ? "" : ": " + reason) + ").";
    return {};
  }
  note.clear();
  return gif;
}

}  // namespace mdem::reports
