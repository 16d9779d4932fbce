// `mdem demo` (see demo_command.hpp).
#include "app/demo_command.hpp"

#include <filesystem>
#include <iostream>

#include "app/output_path.hpp"
#include "app/run_command.hpp"
#include "reports/report.hpp"

namespace mdem::app {

std::string bundled_dir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (const fs::path& p : {exe.parent_path() / "../share/mdem", exe.parent_path() / ".."})
      if (fs::exists(p / "scenarios/rc-pier-elcentro.yaml")) return fs::canonical(p).string();
  return MDEM_SOURCE_DIR;
}

int demo_command(const DemoArgs& args) {
  namespace fs = std::filesystem;
  const fs::path root = bundled_dir();
  // Checked before the folder is made: an earlier demo is replaced only with --force.
  check_output("-o", args.output, OutputKind::demo_folder, {}, args.force);
  fs::create_directories(args.output);
  RunArgs run;
  run.scenario = (root / "scenarios/rc-pier-elcentro.yaml").string();
  run.output = (fs::path(args.output) / "run.h5").string();
  run.threads = args.threads != 0 ? args.threads : -1;  // not given: auto
  run.duration = args.duration;
  run.force = args.force;
  std::cout << "mdem demo: " << run.scenario << " (material "
            << (root / "materials/c30.material.yaml").string()
            << ", calibrated on the pier's random packing by `mdem calibrate materials/c30.mix.yaml`)\n";
  const int status = run_command(run);
  // A pier that collapses ends as rubble, and a disc that falls out of the model's bounds stops
  // the run as unstable (status 4): the run file is complete up to there, and the report of a
  // collapse is the demo's answer, so it is still written. Other failures stop the demo.
  if (status != 0 && status != 4) return status;
  if (status == 4)
    std::cout << "mdem demo: the run stopped early (see above); the report covers it up to there\n";
  reports::ReportOptions opt;
  const fs::path report = fs::path(args.output) / "report";
  reports::generate_report({run.output}, report.string(), opt);
  std::cout << "report: " << (report / "report.html").string() << "\n"
            << "ParaView: open " << (fs::path(args.output) / "run.xdmf").string() << "\n";
  return 0;
}

}  // namespace mdem::app
