// Benchmark: time and evaluations to calibrate the bundled mixes (materials/*.mix.yaml) to the
// default tolerances (f'c, f_t within 3%, E within 5%). Prints CSV; with --write it also
// regenerates the checked-in materials/<name>.material.yaml and curves (what `mdem calibrate`
// writes). Not a timed test.
//
//   mdem_bench_bench_calibrate [--threads N] [--all] [--write] [--out DIR] [mix.yaml ...]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "app/calibrate_command.hpp"
#include "app/material_file.hpp"
#include "mdem/input_error.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  int threads = 2;
  bool all = false, write = false;
  std::string out_dir;
  std::vector<std::string> mixes;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--threads" && k + 1 < argc) threads = std::atoi(argv[++k]);
    else if (a == "--all") all = true;
    else if (a == "--write") write = true;
    else if (a == "--out" && k + 1 < argc) out_dir = argv[++k];
    else if (a == "-h" || a == "--help") {
      std::printf("usage: %s [--threads N] [--all] [--write] [--out DIR] [mix.yaml ...]\n", argv[0]);
      return 0;
    } else mixes.push_back(a);
  }
  const fs::path materials = fs::path(MDEM_SOURCE_DIR) / "materials";
  if (mixes.empty()) {
    if (all)
      for (const char* m : {"c30", "c50", "brick-masonry", "steel"}) mixes.push_back((materials / (std::string(m) + ".mix.yaml")).string());
    else mixes.push_back((materials / "c30.mix.yaml").string());
  }
  const fs::path dir = write ? materials : fs::path(out_dir.empty() ? (fs::temp_directory_path() / "mdem_bench_calibrate").string() : out_dir);
  fs::create_directories(dir);
  std::printf("mix,threads,seeds,evaluations,fit_evaluations,simulations,wall_time_s,reached,E_err,fc_err,ft_err,"
              "fc_std_rel,ft_std_rel,rate_change_fc,rate_change_ft\n");
  int worst = 0;
  for (const std::string& mix : mixes) {
    std::string stem = fs::path(mix).filename().string();
    const auto dot = stem.find(".mix.yaml");
    if (dot != std::string::npos) stem = stem.substr(0, dot);
    mdem::app::CalibrateArgs args;
    args.mix = mix;
    args.output = (dir / (stem + ".material.yaml")).string();
    args.threads = threads;
    int status = 0;
    std::streambuf* const saved = std::cout.rdbuf(std::cerr.rdbuf());  // the summary to stderr, CSV alone on stdout
    try {
      status = mdem::app::calibrate_command(args);
    } catch (const mdem::InputError& e) {
      std::cout.rdbuf(saved);
      std::fprintf(stderr, "%s\n", e.what());
      return 2;
    }
    std::cout.rdbuf(saved);
    worst = std::max(worst, status);
    const mdem::app::MaterialFile m = mdem::app::load_material_file(args.output);
    const auto& t = *m.target;
    const auto& r = *m.measured;
    const auto& f = *m.fit;
    auto rel = [](double v, double ref) { return ref > 0.0 ? v / ref - 1.0 : 0.0; };
    std::printf("%s,%d,%zu,%d,%d,%d,%.1f,%s,%+.4f,%+.4f,%+.4f,%.4f,%.4f,%.4f,%.4f\n", stem.c_str(), threads,
                m.seeds.size(), f.evaluations, f.fit_evaluations, f.simulations, f.wall_time, f.reached ? "yes" : "no",
                rel(r.youngs_modulus, t.youngs_modulus), rel(r.compressive_strength, t.compressive_strength),
                rel(r.tensile_strength, t.tensile_strength),
                r.compressive_strength > 0 ? r.compressive_strength_std / r.compressive_strength : 0.0,
                r.tensile_strength_std / r.tensile_strength, f.rate_change_compression, f.rate_change_tension);
    std::fflush(stdout);
  }
  return worst;
}
