// `mdem demo`: the whole pipeline on bundled defaults — material, RC pier under El Centro, report.
#pragma once
#include <string>

namespace mdem::app {

struct DemoArgs {
  std::string output = "demo-output";
  int threads = 0;        // 0 or -1: auto (RunArgs::threads)
  double duration = 0.0;  // 0: the scenario's
  bool force = false;     // replace an earlier demo's run.h5, run.xdmf and report/
};

int demo_command(const DemoArgs& args);

// Folder of the bundled inputs (scenarios/, materials/, records/): beside the executable's
// install prefix, else the source tree it was built from.
std::string bundled_dir();

}  // namespace mdem::app
