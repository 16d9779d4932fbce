// Writes run.h5 as docs/output.md specifies, and run.xdmf beside it for ParaView.
// The file is written as NAME.partial and renamed when finish() is called, so a half-written
// file is never passed off as whole.
#pragma once
#include <memory>
#include <string>

#include "solver/simulation.hpp"

namespace mdem::solver {

class RunWriter {
 public:
  RunWriter(const std::string& path, const Simulation& sim);
  ~RunWriter();
  void write_frame(const Simulation& sim);
  void write_series(const Simulation& sim);
  // Appends the crack events not yet written.
  void write_cracks(const Simulation& sim);
  // Meta attributes, flush, close, rename NAME.partial → NAME, then write the XDMF file.
  void finish(const Simulation& sim, const std::string& status, bool complete, double step_loop_seconds);
  void flush();
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The XDMF companion of a finished run.h5: discs as points (radius, velocity, division)
// and pore-springs as lines (state), one grid per frame.
void write_xdmf(const std::string& h5_path, const std::string& xdmf_path);

}  // namespace mdem::solver
