// Output paths checked before any work (docs/robustness.md, "Output paths"), and the lock that
// keeps two processes off one output. Nothing here writes the user's files: a refusal leaves
// every existing file byte-identical.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace mdem::app {

// What a command is about to write at a path; each kind knows what an earlier result of its own
// looks like (e.g. an HDF5 file with /meta/version and /frames for a run), so that anything else
// there is refused even with --force.
enum class OutputKind {
  run,             // run.h5 (mdem run): its NAME.xdmf is checked too
  xdmf,            // the ParaView companion of a run: another kind of file there is refused, an
                   // XDMF alone (its run.h5 gone) is replaced
  material,        // material.yaml (mdem calibrate)
  curves_csv,      // NAME.curves.csv
  curves_h5,       // NAME.curves.h5
  report_folder,   // mdem report -o FOLDER: an earlier report.html / summary.json in it is a result
  demo_folder,     // mdem demo -o FOLDER: its run.h5, run.xdmf and report/ are results
};

// Throws mdem::InputError, one line "OPTION PATH: what is there; what to do", when the path is
// a device, FIFO, socket, a folder where a file is expected (or a file where a folder is), one of
// `inputs` (same inode), of another kind than `kind` (by name or by content), or an earlier result
// and `force` is false. A file that does not exist needs an existing folder to go in (a folder
// that does not exist is made, with its parents, by the command).
void check_output(const std::string& option, const std::string& path, OutputKind kind,
                  const std::vector<std::string>& inputs, bool force);

// Throws mdem::InputError, one line "PATH: what is there", when an input is missing, a device,
// FIFO or socket (reading one would block or never end), or a folder where a file is expected.
void check_input(const std::string& path, bool folder_allowed);

// Writing a result failed after the work was done (disk full, I/O error): exit status 5, as for
// `mdem run`; not an InputError, since the input was fine.
class OutputFailed : public std::runtime_error {
 public:
  explicit OutputFailed(const std::string& what) : std::runtime_error(what) {}
};

// An exclusive lock (flock) on LOCK_PATH, held while the object lives; the file is removed when
// it is released. Another process holding it → InputError "PATH: another mdem COMMAND is writing
// it; ...". A lock file left by a killed process holds no lock and is taken over.
class OutputLock {
 public:
  OutputLock(const std::string& lock_path, const std::string& output, const std::string& command);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace mdem::app
