// Benchmark: resolution independence (issue 13). The same physical specimen and the same RC
// member at three disc sizes, each half the last, with one calibrated material; one CSV row per
// size on stdout. Not a timed test: the finest pier takes tens of minutes on one core.
//
//   specimen: the mix's 100 mm × 200 mm virtual specimen with its gravel scaled by 1, 1/2, 1/4
//             (C30: 5–10, 2.5–5, 1.25–2.5 mm), the material of materials/c30.material.yaml adapted
//             to each size by app::material_for (the cohesion scales with d, u_f does not);
//             virtual compression and tension (calibrate::evaluate) and the tension tail
//             (calibrate::measure_fracture_energy) on --seeds seeds: f'c, f_t, E, ε_c1, G_f.
//   pier:     scenarios/rc-pier-elcentro.yaml with its packing diameter set to 100, 50, 25 mm, the
//             first --duration seconds of its record: peak base shear, peak top drift, energy
//             dissipated by cracking and by crushing (/series/fracture_work and crushing_work at
//             the end), cracks and the damage state (reports::summarize).
//
//   mdem_bench_resolution [--part specimen|pier|both] [--seeds N] [--threads N] [--duration S]
//                         [--mix FILE --material FILE] [--scenario FILE] [--sizes 100,50,25]
//                         [--out DIR]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "app/material_file.hpp"
#include "app/mix_file.hpp"
#include "app/run_command.hpp"
#include "calibrate/calibrate.hpp"
#include "mdem/input_error.hpp"
#include "reports/report.hpp"
#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using namespace mdem;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<double> parse_list(const std::string& s) {
  std::vector<double> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) out.push_back(std::atof(item.c_str()));
  return out;
}

void specimen_rows(const std::string& mix_path, const std::string& material_path, int seeds, int threads,
                   const std::vector<double>& gravel) {
  const calibrate::Mix base = app::load_mix_file(mix_path);
  const app::MaterialFile file = app::load_material_file(material_path);
  calibrate::CalibrationOptions options;
  options.threads = threads;
  for (double f : gravel) {
    const auto t0 = std::chrono::steady_clock::now();
    calibrate::Mix mix = base;
    mix.specimen.sizes = structures::SizeDistribution::uniform(file.min_diameter * f, file.max_diameter * f);
    mix.seeds.clear();
    for (int k = 1; k <= seeds; ++k) mix.seeds.push_back(static_cast<uint64_t>(k));
    const std::vector<calibrate::LabSpecimen> specimens = calibrate::make_specimens(mix, threads);
    double d = 0.0;
    int64_t discs = 0;
    for (const auto& s : specimens) {
      d += s.mean_diameter / static_cast<double>(specimens.size());
      discs += s.free_discs;
    }
    std::vector<std::string> warnings;
    const solver::Material m = app::material_for(file, mix.specimen.thickness, d, "random", &warnings);
    const calibrate::Evaluation ev = calibrate::evaluate(specimens, m, mix, options);
    const calibrate::FractureEnergy fe = calibrate::measure_fracture_energy(specimens, m, mix, options);
    const calibrate::Measured& r = ev.measured;
    std::printf("specimen,%.4g,%lld,%d,%.4g,%.4g,%.4g,%.4g,%.4g,%.4g,%d,,,,,,,,%.1f\n", d * 1e3,
                static_cast<long long>(discs / static_cast<int64_t>(specimens.size())), seeds,
                r.compressive_strength.mean / 1e6, r.tensile_strength.mean / 1e6, r.youngs_modulus.mean / 1e9,
                r.strain_at_peak.mean * 1e3, fe.energy.mean, fe.energy.std, fe.reached, seconds_since(t0));
    std::fflush(stdout);
  }
}

void pier_rows(const std::string& scenario, const std::vector<double>& sizes_mm, double duration, int threads,
               const fs::path& out_dir) {
  std::ifstream in(scenario);
  std::stringstream text;
  text << in.rdbuf();
  const std::regex diameter(R"((packing:[^\n]*diameter:\s*)[0-9.]+\s*mm)");
  if (!std::regex_search(text.str(), diameter)) throw InputError(scenario + ": no `packing: {... diameter: N mm}` line");
  for (double size : sizes_mm) {
    const auto t0 = std::chrono::steady_clock::now();
    char value[32];
    std::snprintf(value, sizeof value, "%g mm", size);
    std::smatch m;
    const std::string original = text.str();
    std::regex_search(original, m, diameter);
    // Next to the original, so that its relative paths (materials, record) resolve the same.
    const fs::path tmp = fs::path(scenario).parent_path() / (".resolution-" + std::to_string(static_cast<int>(size)) + "mm.yaml");
    std::ofstream(tmp) << m.prefix().str() << m[1].str() << value << m.suffix().str();
    const fs::path h5 = out_dir / ("pier-" + std::to_string(static_cast<int>(size)) + "mm.h5");
    app::RunArgs args;
    args.scenario = tmp.string();
    args.output = h5.string();
    args.duration = duration;
    args.threads = threads;
    args.quiet = true;
    args.checkpoint_every = "off";
    int status = 0;
    try {
      status = app::run_command(args);
    } catch (...) {
      fs::remove(tmp);
      throw;
    }
    fs::remove(tmp);
    // What a user reads: the report's summary.json.
    const fs::path report = out_dir / ("report-" + std::to_string(static_cast<int>(size)) + "mm");
    reports::ReportOptions ro;
    ro.pdf = false;
    ro.animation = false;
    reports::generate_report({h5.string()}, report.string(), ro);
    const nlohmann::json s = nlohmann::json::parse(std::ifstream(report / "summary.json"));
    auto number = [&](const char* key) { return s[key].is_number() ? s[key].get<double>() : 0.0; };
    std::printf("pier,%g,%lld,,,,,,,,,%.4g,%.4g,%.4g,%.4g,%lld,%s,%d,%.1f\n", size, s["particles"].get<long long>(),
                number("peak_base_shear") / 1e3, number("max_drift") * 100.0, number("fracture_work"), number("crushing_work"),
                s["cracks"]["total"].get<long long>(), s["damage_state"].get<std::string>().c_str(), status,
                seconds_since(t0));
    std::fflush(stdout);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path src(MDEM_SOURCE_DIR);
  std::string part = "both", mix = (src / "materials/c30.mix.yaml").string(),
              material = (src / "materials/c30.material.yaml").string(),
              scenario = (src / "scenarios/rc-pier-elcentro.yaml").string();
  std::string out_dir = (fs::temp_directory_path() / "mdem_bench_resolution").string();
  int seeds = 3, threads = 1;
  double duration = 8.0;
  std::vector<double> sizes = {100, 50, 25}, gravel = {1.0, 0.5, 0.25};
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto next = [&] { return k + 1 < argc ? std::string(argv[++k]) : std::string(); };
    if (a == "--part") part = next();
    else if (a == "--seeds") seeds = std::atoi(next().c_str());
    else if (a == "--threads") threads = std::atoi(next().c_str());
    else if (a == "--duration") duration = std::atof(next().c_str());
    else if (a == "--mix") mix = next();
    else if (a == "--material") material = next();
    else if (a == "--scenario") scenario = next();
    else if (a == "--sizes") sizes = parse_list(next());
    else if (a == "--gravel") gravel = parse_list(next());
    else if (a == "--out") out_dir = next();
    else {
      std::printf("usage: %s [--part specimen|pier|both] [--seeds N] [--threads N] [--duration S] [--mix FILE "
                  "--material FILE] [--scenario FILE] [--sizes 100,50,25] [--gravel 1,0.5,0.25] [--out DIR]\n", argv[0]);
      return a == "-h" || a == "--help" ? 0 : 2;
    }
  }
  fs::create_directories(out_dir);
  std::printf("part,size_mm,discs,seeds,fc_MPa,ft_MPa,E_GPa,strain_at_peak_permil,Gf_J_m2,Gf_std,Gf_seeds,"
              "peak_base_shear_kN,peak_drift_pct,fracture_work_J,crushing_work_J,cracks,damage_state,exit,wall_s\n");
  try {
    if (part == "specimen" || part == "both") specimen_rows(mix, material, seeds, threads, gravel);
    if (part == "pier" || part == "both") pier_rows(scenario, sizes, duration, threads, out_dir);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
