// Output paths checked before any work, and the output lock (see output_path.hpp).
#include "app/output_path.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "h5/file.hpp"
#include "mdem/input_error.hpp"

namespace mdem::app {
namespace {

namespace fs = std::filesystem;

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string head_of(const std::string& path, std::size_t bytes) {
  std::ifstream f(path, std::ios::binary);
  std::string s(bytes, '\0');
  f.read(s.data(), static_cast<std::streamsize>(bytes));
  s.resize(static_cast<std::size_t>(f.gcount()));
  return s;
}

const char* what_kind(OutputKind k) {
  switch (k) {
    case OutputKind::run: return "an mdem run";
    case OutputKind::xdmf: return "the XDMF file of an mdem run";
    case OutputKind::material: return "an mdem material";
    case OutputKind::curves_csv: return "mdem calibration curves";
    case OutputKind::curves_h5: return "mdem calibration curves";
    case OutputKind::report_folder: return "an mdem report";
    case OutputKind::demo_folder: return "an mdem demo";
  }
  return "an mdem result";
}

// "a character device", "a FIFO", ...; empty for a regular file or a folder.
std::string special_file(const struct stat& st) {
  if (S_ISCHR(st.st_mode)) return "a character device";
  if (S_ISBLK(st.st_mode)) return "a block device";
  if (S_ISFIFO(st.st_mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(st.st_mode)) return "a socket";
  if (!S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) return "not a regular file";
  return "";
}

// What an existing, non-empty regular file holds, as far as `kind` is concerned: "" when it is a
// result of that kind, else why it is something else.
std::string foreign_content(const std::string& path, OutputKind kind) {
  switch (kind) {
    case OutputKind::run:
    case OutputKind::curves_h5: {
      if (!h5::is_hdf5(path)) return "is not an HDF5 file";
      try {
        const h5::File f(path, h5::File::Mode::read);
        const bool ours = kind == OutputKind::run
                              ? f.exists("/meta") && f.attr_string("/meta", "version").has_value() && f.exists("/frames")
                              : f.exists("/tests") && f.exists("/target") && !f.exists("/frames");
        if (!ours) return kind == OutputKind::run ? "is an HDF5 file that is not an mdem run"
                                                  : "is an HDF5 file that is not mdem calibration curves";
      } catch (const h5::Error&) {
        return "is an HDF5 file mdem cannot open (in use by another program, or damaged)";
      }
      return "";
    }
    case OutputKind::xdmf:
      return head_of(path, 4096).find("<Xdmf") != std::string::npos ? "" : "is not an XDMF file";
    case OutputKind::material: {
      const std::string text = head_of(path, 1 << 16);
      return text.rfind("micro:", 0) == 0 || text.find("\nmicro:") != std::string::npos
                 ? ""
                 : "is not an mdem material file (no `micro:`)";
    }
    case OutputKind::curves_csv:
      return head_of(path, 64).rfind("test,seed,time,", 0) == 0 ? "" : "is not an mdem curves file";
    case OutputKind::report_folder:
    case OutputKind::demo_folder:
      return "";
  }
  return "";
}

bool same_file(const struct stat& a, const std::string& other) {
  struct stat b {};
  return ::stat(other.c_str(), &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

bool is_folder_kind(OutputKind k) { return k == OutputKind::report_folder || k == OutputKind::demo_folder; }

}  // namespace

void check_input(const std::string& path, bool folder_allowed) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw InputError(path + ": not found");
  if (const std::string special = special_file(st); !special.empty())
    throw InputError(path + ": is " + special + ", not a file; give the file itself");
  if (S_ISDIR(st.st_mode) && !folder_allowed) throw InputError(path + ": is a folder, not a file");
}

void check_output(const std::string& option, const std::string& path, OutputKind kind,
                  const std::vector<std::string>& inputs, bool force) {
  const std::string at = option + " " + path + ": ";
  const std::string keep = "; not replacing it";
  if (path.empty()) throw InputError(option + ": expected a path, got \"\"");
  if (kind == OutputKind::run) {
    for (const char* other : {".xdmf", ".xmf", ".yaml", ".yml", ".csv", ".json", ".html", ".pdf", ".txt", ".at2",
                              ".AT2", ".partial", ".checkpoint", ".lock", ".journal"})
      if (ends_with(path, other))
        throw InputError(at + "expected a NAME.h5 name (NAME.xdmf for ParaView is written beside it), got a " +
                         other + " name; not writing there");
  }
  if (kind == OutputKind::material && !ends_with(path, ".yaml") && !ends_with(path, ".yml"))
    throw InputError(at + "expected a NAME.material.yaml name, got \"" + fs::path(path).filename().string() + "\"");

  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno != ENOENT) throw InputError(at + "cannot inspect it: " + std::strerror(errno));
    if (is_folder_kind(kind)) return;  // made with its parents
    std::error_code ec;
    const fs::path folder = fs::absolute(path, ec).parent_path();
    if (!fs::is_directory(folder, ec))
      throw InputError(at + "the folder " + folder.string() + " does not exist");
    return;
  }
  const std::string special = special_file(st);
  if (!special.empty())
    throw InputError(at + "is " + special + ", not a " + (is_folder_kind(kind) ? "folder" : "file") + keep +
                     " (mdem writes only regular files; give another -o)");
  for (const std::string& input : inputs)
    if (same_file(st, input)) throw InputError(at + "is the input file " + input + " itself" + keep + "; give another -o");

  if (is_folder_kind(kind)) {
    if (!S_ISDIR(st.st_mode))
      throw InputError(at + "exists and is a file, not a folder" + keep + "; give a folder name");
    const std::vector<std::string> results =
        kind == OutputKind::report_folder ? std::vector<std::string>{"report.html", "summary.json"}
                                          : std::vector<std::string>{"run.h5", "run.xdmf", "report"};
    for (const std::string& r : results) {
      const fs::path inside = fs::path(path) / r;
      std::error_code ec;
      if (fs::exists(inside, ec) && !force)
        throw InputError(at + "holds " + what_kind(kind) + " (" + inside.string() + ")" + keep +
                         " (--force replaces an existing result)");
    }
    return;
  }
  if (S_ISDIR(st.st_mode))
    throw InputError(at + "is a folder; give a file name such as " +
                     (fs::path(path) / (kind == OutputKind::material ? "NAME.material.yaml" : "run.h5")).string());
  if (st.st_size == 0) return;  // an empty file holds nothing to lose
  const std::string foreign = foreign_content(path, kind);
  if (!foreign.empty()) throw InputError(at + "exists and " + foreign + keep + " (a typo in -o?)");
  // A run's XDMF is derived from its run.h5 (refused without --force when it exists): alone,
  // it describes a run that is gone, and is replaced.
  if (!force && kind != OutputKind::xdmf)
    throw InputError(at + "holds " + what_kind(kind) + " already" + keep + " (--force replaces an existing result)");
}

OutputLock::OutputLock(const std::string& lock_path, const std::string& output, const std::string& command)
    : path_(lock_path) {
  // Open, lock, then check that the locked file is still the one at lock_path: a process that
  // released it may have removed it in between, and a lock on a removed file keeps no one out.
  for (int attempt = 0; attempt < 100; ++attempt) {
    const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0)
      throw InputError(output + ": cannot create the lock file " + path_ + ": " + std::strerror(errno) +
                       " (is the folder writable?)");
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int e = errno;
      ::close(fd);
      if (e == EWOULDBLOCK)
        throw InputError(output + ": another mdem " + command + " is writing it; choose another -o or stop that " +
                         command);
      throw InputError(output + ": cannot lock " + path_ + ": " + std::strerror(e));
    }
    struct stat held {}, now {};
    if (::fstat(fd, &held) == 0 && ::stat(path_.c_str(), &now) == 0 && held.st_dev == now.st_dev &&
        held.st_ino == now.st_ino) {
      fd_ = fd;
      return;
    }
    ::close(fd);
  }
  throw InputError(output + ": cannot take the lock " + path_ + " (it keeps changing)");
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  ::unlink(path_.c_str());  // while still held: a waiting process then sees another inode and retries
  ::close(fd_);
}

}  // namespace mdem::app
