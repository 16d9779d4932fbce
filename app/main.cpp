// mdem command line: run, calibrate, report, demo, sweep. Bad input: one line on stderr, exit status 2.
#include <CLI/CLI.hpp>
#include <gsl/gsl_version.h>
#include <omp.h>

#include <Eigen/Core>
#include <algorithm>
#include <nlopt.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/calibrate_command.hpp"
#include "app/input_ranges.hpp"
#include "app/demo_command.hpp"
#include "app/output_path.hpp"
#include "app/run_command.hpp"
#include "app/sweep_command.hpp"
#include "app/units.hpp"
#include "h5/file.hpp"
#include "mdem/physics_version.hpp"
#include "mdem/input_error.hpp"
#include "reports/calibration_report.hpp"
#include "reports/report.hpp"
#include "reports/sweep_report.hpp"

namespace {

std::vector<double> parse_times(const std::string& list) {
  std::vector<double> out;
  std::stringstream ss(list);
  for (std::string item; std::getline(ss, item, ',');) {
    try {
      std::size_t used = 0;
      const double t = std::stod(item, &used);
      // "nan" and "inf" parse as numbers: a figure captioned "t = nan s" is no stage.
      if (used != item.size() || !std::isfinite(t) || !mdem::app::inside(t, mdem::app::ranges::load_time))
        throw std::invalid_argument(item);
      out.push_back(t);
    } catch (const std::exception&) {
      throw mdem::InputError("--stages: expected times in seconds separated by commas, each " +
                             mdem::app::range_text(mdem::app::Dimension::time, mdem::app::ranges::load_time) + ", got \"" +
                             item + "\"");
    }
  }
  return out;
}

// --duration: seconds, or a time with its unit as in the YAML ("10 ms", "2.5s", "1 min").
// CLI11's PositiveNumber lets "nan" through (nan <= 0 is false), and a run then kept the
// scenario's duration without a word. The validator turns the text into seconds.
const CLI::Validator kDuration(
    [](std::string& text) -> std::string {
      double v = 0.0;
      try {
        std::size_t used = 0;
        v = std::stod(text, &used);
        if (used != text.size()) v = mdem::app::parse_quantity(text, mdem::app::Dimension::time);
      } catch (const std::exception&) {
        v = 0.0;
      }
      // The range of the scenario's own `duration:` (app/input_ranges.hpp).
      if (std::isfinite(v) && mdem::app::inside(v, mdem::app::ranges::run_duration)) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.17g", v);
        text = buf;
        return "";
      }
      return "expected " + mdem::app::range_text(mdem::app::Dimension::time, mdem::app::ranges::run_duration) +
             " (seconds, or with a unit: 10 ms, 2 s, 1 min), got \"" + text + "\"";
    },
    "TIME");

// "mdem 0.1.0 (commit 1a2b3c4)" and the libraries it was built with.
std::string version_text() {
  std::ostringstream o;
  o << "mdem " << MDEM_VERSION << " (commit " << MDEM_COMMIT << ", physics version " << mdem::kPhysicsVersion << ")\n"
    << "built with HDF5 " << mdem::h5::library_version() << ", Eigen " << EIGEN_WORLD_VERSION << "."
    << EIGEN_MAJOR_VERSION << "." << EIGEN_MINOR_VERSION << ", GSL " << GSL_VERSION << ", NLopt " << nlopt::version_major()
    << "." << nlopt::version_minor() << "." << nlopt::version_bugfix() << ", CLI11 " << CLI11_VERSION << ", OpenMP "
    << _OPENMP;
  const std::string mpi = mdem::app::mpi_library_version();
  o << ", MPI " << (mpi.empty() ? "none (mdem sweep runs on local cores only)" : mpi);
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  mdem::h5::skip_library_teardown_at_exit();  // a file given up on (disk full) must not crash the exit
  CLI::App app{"mdem — Modified Distinct Element Method: how concrete structures crack and fail under earthquakes"};
  app.set_version_flag("-V,--version", version_text());
  app.require_subcommand(1);
  app.footer("Examples:\n  mdem run scenarios/paper/fig10-rc-short-rebars-sine.yaml -o run.h5\n"
             "  mdem report run.h5 -o report/\n  mdem calibrate materials/c30.mix.yaml -o c30.material.yaml\n"
             "  mdem demo -o demo-output");

  mdem::app::RunArgs run;
  auto* run_cmd = app.add_subcommand("run", "Run a scenario and write run.h5 (+ run.xdmf for ParaView)");
  run_cmd->footer("Examples:\n  mdem run scenarios/rc-pier-elcentro.yaml -o pier.h5 --duration 8s\n"
                  "  mdem run --resume pier.h5\n  nohup mdem run my-wall.yaml -o wall.h5 --progress-every 1min &");
  auto* run_scenario = run_cmd->add_option("scenario", run.scenario, "scenario.yaml (not with --resume)")
                           ->check(CLI::ExistingFile);
  auto* run_output = run_cmd->add_option("-o,--output", run.output, "output file")->capture_default_str();
  run_cmd->add_option("--resume", run.resume, "continue an interrupted or killed run: its run.h5 (the scenario, "
                                              "output and end time are the run's own)")
      ->excludes(run_scenario)
      ->excludes(run_output);
  run_cmd->add_option("--checkpoint-every", run.checkpoint_every,
                      "checkpoint into OUTPUT.checkpoint every N steps (20000) or wall time (30s, 10min, 1h); off")
      ->capture_default_str();
  std::string run_threads, cal_threads, demo_threads;
  run_cmd->add_option("--threads", run_threads,
                      "auto (default: the usable cores) or N (at most N); fewer while fewer run faster; results are "
                      "identical for any count");
  run_cmd->add_flag("--fixed-threads", run.fixed_threads,
                    "keep the thread count throughout (no stepping down when a core is taken)");
  run_cmd->add_option("--duration", run.duration, "simulated time (seconds, or with a unit: 10 ms, 8 s, 1 min), instead of the scenario's")
      ->transform(kDuration);
  run_cmd->add_flag("--force", run.force, "replace an existing run at OUTPUT (never a file of another kind)");
  run_cmd->add_flag("-q,--quiet", run.quiet, "no progress line");
  run_cmd->add_option("--progress-every", run.progress_every,
                      "wall time between progress lines when stderr is not a terminal, and in OUTPUT's .log (30s, 2min, off)")
      ->capture_default_str();
  run_cmd->add_flag("--allow-uncalibrated", run.allow_uncalibrated,
                    "run a material on a packing it was not calibrated on (adapted; the warning is kept in run.h5)");

  mdem::app::CalibrateArgs cal;
  auto* cal_cmd = app.add_subcommand("calibrate", "Fit micro-parameters to a concrete mix (writes material.yaml)");
  cal_cmd->footer("Examples:\n  mdem calibrate materials/c30.mix.yaml -o my-c30.material.yaml\n"
                  "  mdem report my-c30.curves.h5 -o c30-report/   # the virtual tests against the targets");
  cal_cmd->add_option("mix", cal.mix, "mix.yaml")->required()->check(CLI::ExistingFile);
  cal_cmd->add_option("-o,--output", cal.output, "material.yaml to write")->required();
  cal_cmd->add_option("--threads", cal_threads,
                      "auto (default: the usable cores) or N (independent virtual tests in parallel)");
  cal_cmd->add_option("--seeds", cal.seeds, "packing seeds (default: as in mix.yaml)")->check(CLI::Range(1, 100));
  cal_cmd->add_flag("--strict", cal.strict, "exit 1 when a target cannot be reached");
  cal_cmd->add_flag("--force", cal.force, "replace an existing calibration at OUTPUT (never a file of another kind)");

  std::vector<std::string> report_inputs;
  std::string report_out = "report";
  std::string stages;
  bool no_pdf = false, no_animation = false, report_force = false;
  auto* rep_cmd = app.add_subcommand("report", "Damage report (HTML, figures, summary.json) from one or more run.h5");
  rep_cmd->footer("Examples:\n  mdem report pier.h5 -o pier-report/\n"
                  "  mdem report fig9.h5 fig10.h5 -o compare/   # side by side\n  mdem report run.h5 --stages 0.5,1,2\n"
                  "  mdem report ida/   # a sweep: IDA and fragility curves, ida/report.html");
  rep_cmd->add_option("runs", report_inputs,
                      "run.h5 files (several: side by side), or one sweep folder (or its sweep.h5)")
      ->required();
  rep_cmd->add_option("-o,--output", report_out, "output folder")->capture_default_str();
  rep_cmd->add_option("--stages", stages, "stage times in seconds, e.g. 0.1,0.2,0.5 (default: automatic)");
  rep_cmd->add_flag("--no-pdf", no_pdf, "skip report.pdf");
  rep_cmd->add_flag("--no-animation", no_animation, "skip the crack animation");
  rep_cmd->add_flag("--force", report_force, "replace an existing report in the output folder");

  mdem::app::DemoArgs demo;
  auto* demo_cmd = app.add_subcommand("demo", "Calibrated material + RC pier under El Centro + report, on bundled defaults");
  demo_cmd->footer("Example:\n  mdem demo -o demo-output   # demo-output/run.h5, run.log, report/report.html");
  demo_cmd->add_option("-o,--output", demo.output, "output folder")->capture_default_str();
  demo_cmd->add_option("--threads", demo_threads, "auto (default) or N, as for run");
  demo_cmd->add_option("--duration", demo.duration, "simulated time in seconds (default: the scenario's)")
      ->transform(kDuration);
  demo_cmd->add_flag("--force", demo.force, "replace an earlier demo in the output folder");

  mdem::app::SweepArgs sweep;
  auto* sweep_cmd = app.add_subcommand("sweep", "Record suite (IDA): every record x level x seed of sweep.yaml as a run, "
                                                "on local cores or under mpirun; DIR/sweep.h5 + sweep.csv");
  sweep_cmd->footer("Examples:\n  mdem sweep scenarios/sweeps/pier-ida.yaml -o pier-ida/ --jobs 2\n"
                    "  mdem sweep pier-ida.yaml -o pier-ida/      # again: skips finished runs, resumes the others\n"
                    "  mpirun -n 8 mdem sweep pier-ida.yaml -o /shared/pier-ida/\n  mdem report pier-ida/");
  sweep_cmd->add_option("sweep", sweep.sweep_file, "sweep.yaml")->required()->check(CLI::ExistingFile);
  sweep_cmd->add_option("-o,--output", sweep.output, "output folder (runs/, sweep.h5, sweep.csv, sweep.log)")->required();
  sweep_cmd->add_option("--jobs", sweep.jobs, "runs at a time on this machine (default: the usable cores); not under mpirun")
      ->check(CLI::Range(1, 1024));
  sweep_cmd->add_flag("--force", sweep.force, "start over: remove the folder's earlier runs and table");

  // `mdem help [command]`, `mdem version`, and a word that is no command (CLI11 would say only
  // "A subcommand is required").
  const std::vector<std::string> commands = {"run", "calibrate", "report", "demo", "sweep"};
  if (argc >= 2 && argv[1][0] != '-') {
    const std::string first = argv[1];
    if (first == "help") {
      const std::string of = argc >= 3 ? argv[2] : "";
      for (auto* sub : app.get_subcommands({}))
        if (sub->get_name() == of) {
          std::cout << sub->help();
          return 0;
        }
      std::cout << app.help();
      return 0;
    }
    if (first == "version") {
      std::cout << version_text() << "\n";
      return 0;
    }
    if (std::find(commands.begin(), commands.end(), first) == commands.end()) {
      std::cerr << "mdem: unknown command \"" << first << "\"; the commands are run, calibrate, report, demo, sweep "
                << "(mdem help COMMAND)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
    for (int k = 0; k < argc; ++k) run.command_line += (k ? " " : "") + std::string(argv[k]);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // Bad command line: one line and status 2, like any other bad input.
    std::cerr << "mdem: " << e.what() << " (mdem --help)\n";
    return 2;
  }
  try {
    // --threads: "auto" is -1, not given 0 (run: the scenario's key, else auto).
    if (!run_threads.empty()) run.threads = mdem::app::parse_threads(run_threads);
    if (!demo_threads.empty()) demo.threads = mdem::app::parse_threads(demo_threads);
    cal.threads = cal_threads.empty() ? -1 : mdem::app::parse_threads(cal_threads);
    if (*run_cmd) return mdem::app::run_command(run);
    if (*cal_cmd) return mdem::app::calibrate_command(cal);
    if (*rep_cmd) {
      // A folder: a sweep's (sweep.h5), else a run's (run.h5). A sweep's report goes into its own
      // folder unless -o says otherwise, replacing the earlier one: it is derived from sweep.h5,
      // which the sweep rewrites after every run.
      // A device or FIFO among the inputs would block HDF5's read, or never end.
      for (const std::string& in : report_inputs) mdem::app::check_input(in, report_inputs.size() == 1);
      if (report_inputs.size() == 1 && std::filesystem::is_directory(report_inputs[0]) &&
          !mdem::reports::is_sweep_input(report_inputs[0])) {
        const std::filesystem::path run_h5 = std::filesystem::path(report_inputs[0]) / "run.h5";
        if (!std::filesystem::exists(run_h5))
          throw mdem::InputError(report_inputs[0] +
                                 ": holds neither sweep.h5 (mdem sweep) nor run.h5 (mdem run); give a run.h5 file or a "
                                 "sweep folder");
        report_inputs[0] = run_h5.string();
      }
      if (report_inputs.size() == 1 && mdem::reports::is_sweep_input(report_inputs[0])) {
        const std::filesystem::path in(report_inputs[0]);
        if (rep_cmd->count("-o") == 0)
          report_out = std::filesystem::is_directory(in) ? in.string() : in.parent_path().string();
        else
          mdem::app::check_output("-o", report_out, mdem::app::OutputKind::report_folder, report_inputs, report_force);
        if (report_out.empty()) report_out = ".";
        mdem::reports::generate_sweep_report(report_inputs[0], report_out);
        std::cout << "wrote " << (std::filesystem::path(report_out) / "report.html").string() << "\n";
        return 0;
      }
      mdem::reports::ReportOptions opt;
      opt.stage_times = parse_times(stages);
      mdem::app::check_output("-o", report_out, mdem::app::OutputKind::report_folder, report_inputs, report_force);
      opt.pdf = !no_pdf;
      opt.animation = !no_animation;
      if (report_inputs.size() == 1 && mdem::reports::is_calibration_file(report_inputs[0]))
        mdem::reports::generate_calibration_report(report_inputs[0], report_out);
      else
        mdem::reports::generate_report(report_inputs, report_out, opt);
      std::cout << "wrote " << (std::filesystem::path(report_out) / "report.html").string() << "\n";
      return 0;
    }
    if (*demo_cmd) return mdem::app::demo_command(demo);
    if (*sweep_cmd) {
      sweep.command_line = run.command_line;
      return mdem::app::sweep_command(sweep);
    }
  } catch (const mdem::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mdem: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
