// Writes run.h5 as docs/output.md specifies, and run.xdmf beside it for ParaView.
// The file is written as NAME.partial and renamed when finish() is called, so a half-written
// file is never passed off as whole. Checkpoints (docs/robustness.md) go to NAME.checkpoint:
// a copy of NAME.partial as it was at that step, closed and consistent, plus /checkpoint.
// From the first frame to the end NAME.partial is in HDF5's SWMR mode, flushed every frame, so
// that h5py (swmr=True) can follow a running run (docs/output.md, "Looking at a running run").
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "solver/checkpoint.hpp"
#include "solver/simulation.hpp"

namespace mdem::h5 {
class File;
}

namespace mdem::solver {

class RunWriter {
 public:
  // A new run: NAME.partial with /meta and the fixed datasets.
  RunWriter(const std::string& path, const Simulation& sim, const std::string& scenario_path, const std::vector<std::string>& facts,
            const std::vector<std::string>& warnings = {});
  // A resumed run: copies `checkpoint_file` to NAME.partial, restores sim and *loop from its
  // /checkpoint, cuts every appendable dataset back to its rows at the checkpoint and removes
  // /checkpoint. Damage is a std::runtime_error, a different model an InputError.
  RunWriter(const std::string& path, Simulation& sim, const std::string& checkpoint_file, LoopState* loop);
  ~RunWriter();
  void write_frame(const Simulation& sim);
  void write_series(const Simulation& sim, const Observables& o);
  // Appends the crack events not yet written.
  void write_cracks(const Simulation& sim);
  // Periodic checkpoint: NAME.partial is flushed and closed, copied to NAME.checkpoint.tmp, given
  // /checkpoint, synced to disk and renamed to NAME.checkpoint; then NAME.partial is reopened.
  void checkpoint(const Simulation& sim, const LoopState& loop);
  // Adds /checkpoint to NAME.partial itself, so that the finished file is resumable (after a stop).
  // This, finish(), materials() and meta() add objects or attributes: they end the SWMR phase (the
  // file is closed and reopened), and readers see nothing more until the run ends.
  void checkpoint_in_place(const Simulation& sim, const LoopState& loop);
  // Meta attributes, flush, close, rename NAME.partial → NAME, write the XDMF file, and remove
  // NAME.checkpoint (NAME is now at least as far on).
  void finish(const Simulation& sim, const std::string& status, bool complete, double step_loop_seconds);
  // /divisions/material and /divisions/properties: what each division's material is (its name
  // and file) and its macroscopic properties as the input gave them, one line each (a new run).
  void materials(const std::vector<std::string>& names, const std::vector<std::string>& properties);
  // A string attribute of /meta (e.g. thread_history), written now.
  void meta(const std::string& key, const std::string& value);
  // After an output failure: closes what it can and leaves NAME.partial and NAME.checkpoint as they are.
  void abandon() noexcept;
  const std::vector<std::string>& warnings() const;  // e.g. the XDMF file could not be written
  int64_t last_frame_step() const;  // step of the last frame written, −1 before the first
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The views of each frame that run.xdmf reads, /xdmf/<array>/<frame> (virtual datasets over
// /frames/<array>, docs/output.md); replaces those already there. Called by finish().
void write_frame_views(h5::File& f);
// The XDMF companion of a finished run.h5 (with its frame views): discs as vertex cells (radius,
// velocity, rotation, division) and pore-springs as lines (state, normal force, division), one
// grid per frame, times with all 17 digits, the division names in an Information element.
void write_xdmf(const std::string& h5_path, const std::string& xdmf_path);

// Copies a file; with `durable`, syncs the copy to disk before returning. A reflink (copy on
// write) where the file system offers one, else copy_file_range, else read/write.
void copy_file(const std::string& from, const std::string& to, bool durable);
// Renames and then syncs the folder, so the new name survives a crash of the machine.
void durable_rename(const std::string& from, const std::string& to);

}  // namespace mdem::solver
