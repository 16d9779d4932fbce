// `mdem calibrate`: mix.yaml → material.yaml + virtual test curves (see calibrate_command.hpp).
#include "app/calibrate_command.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "app/material_file.hpp"
#include "app/mix_file.hpp"
#include "app/output_path.hpp"
#include "app/yaml_reader.hpp"
#include "calibrate/calibrate.hpp"
#include "calibrate/curves.hpp"
#include "calibrate/journal.hpp"
#include "mdem/input_error.hpp"
#include "solver/threads.hpp"

namespace mdem::app {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// "materials/c30.material.yaml" → "materials/c30".
std::string stem_of(const std::string& output) {
  for (const char* tail : {".material.yaml", ".material.yml", ".yaml", ".yml"})
    if (ends_with(output, tail)) return output.substr(0, output.size() - std::string(tail).size());
  return output;
}

std::string line(const char* f, double a, double b = 0.0, double c = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

void summary(std::ostream& o, const calibrate::Calibration& c, int threads, const std::vector<std::string>& files) {
  const calibrate::Mix& mix = c.mix;
  const calibrate::Measured& m = c.measured;
  o << (mix.name.empty() ? std::string("mix") : mix.name) << ": " << (c.reached ? "targets met" : "targets NOT met")
    << line(" in %.1f s (%.0f strength evaluations, ", c.wall_time, c.evaluations) << c.simulations
    << " virtual tests";
  if (c.recalled > 0) o << ", " << c.recalled << " of them recalled from the journal";
  o << ", " << threads << (threads == 1 ? " thread)\n" : " threads)\n");
  o << "                        target        measured (mean ± sd over " << c.tests.size() << " seeds)\n";
  auto rel = [](double v, double t) { return t > 0.0 ? line("   (%+.1f%%)", 100.0 * (v / t - 1.0)) : std::string(); };
  o << line("  Young's modulus       %7.2f GPa   %7.2f ± %.2f GPa", mix.youngs_modulus / 1e9, m.youngs_modulus.mean / 1e9,
            m.youngs_modulus.std / 1e9)
    << rel(m.youngs_modulus.mean, mix.youngs_modulus) << "\n";
  o << line("  Poisson's ratio       %7.3f       %7.3f ± %.3f\n", mix.poisson_ratio, m.poisson_ratio.mean, m.poisson_ratio.std);
  if (!c.tension_only)
    o << line("  compressive strength  %7.2f MPa   %7.2f ± %.2f MPa", mix.compressive_strength / 1e6,
              m.compressive_strength.mean / 1e6, m.compressive_strength.std / 1e6)
      << rel(m.compressive_strength.mean, mix.compressive_strength) << "\n";
  o << line(c.tension_only ? "  yield strength        %7.2f MPa   %7.2f ± %.2f MPa" : "  tensile strength      %7.2f MPa   %7.2f ± %.2f MPa",
            mix.tensile_strength / 1e6, m.tensile_strength.mean / 1e6, m.tensile_strength.std / 1e6)
    << rel(m.tensile_strength.mean, mix.tensile_strength) << (mix.tensile_from_eurocode ? "   (target: Eurocode 2 f_ctm)" : "")
    << "\n";
  if (mix.strain_at_peak > 0.0)
    o << line("  strain at peak        %7.3f ‰     %7.3f ± %.3f ‰", mix.strain_at_peak * 1e3, m.strain_at_peak.mean * 1e3,
              m.strain_at_peak.std * 1e3)
      << rel(m.strain_at_peak.mean, mix.strain_at_peak) << (mix.strain_at_peak_from_eurocode ? "   (target: Eurocode 2 eps_c1)" : "")
      << (c.compression_peak_strain > 0.0 ? line("   (springs' compressive curve: eps_p %.3g ‰, k %.2f)", c.compression_peak_strain * 1e3,
                                                 c.material.compression_shape)
                                          : std::string("   (linear in compression)"))
      << "\n";
  else
    o << line("  strain at peak              -       %7.3f ± %.3f ‰\n", m.strain_at_peak.mean * 1e3, m.strain_at_peak.std * 1e3);
  if (mix.fracture_energy > 0.0)
    o << line("  fracture energy       %7.1f J/m2  %7.1f ± %.1f J/m2", mix.fracture_energy, m.fracture_energy.mean,
              m.fracture_energy.std)
      << rel(m.fracture_energy.mean, mix.fracture_energy)
      << (mix.fracture_energy_from_fib ? "   (target: fib MC2010 73·f_cm^0.18)" : "") << "\n";
  for (const calibrate::RatioRange& r : c.ratio_ranges)
    o << line("  f'c/f_t at alpha %.2f: %.1f", r.alpha, r.low) << line(" (C/(kn(beta-1)d) = %.3g) to %.1f", r.kappa_low, r.high)
      << line(" (%.3g)\n", r.kappa_high);
  if (!c.tension_only)
    o << line("  f'c/f_t target %.1f, measured %.1f\n", mix.compressive_strength / mix.tensile_strength,
              m.tensile_strength.mean > 0 ? m.compressive_strength.mean / m.tensile_strength.mean : 0.0);
  const solver::Material& x = c.material;
  o << line("  micro: alpha %.3g, beta - 1 = %.4g, cohesion %.4g N", x.alpha, x.beta - 1.0, x.cohesion)
    << line(", softening_opening %.4g m (crack factor %.3g)", x.softening_opening, c.crack_factor)
    << line(", kn_pore %.4g N/m, ks_pore %.4g N/m", x.kn_pore, x.ks_pore)
    << line(", kn_contact %.4g N/m, ks_contact %.4g N/m\n", x.kn_contact, x.ks_contact);
  o << "  fit: " << c.algorithm << line(", %.0f NLopt evaluations", c.fit_evaluations)
    << line("; half the loading rate changes the mean peak by %.2f%% (compression), %.2f%% (tension)\n",
            100.0 * c.rate_change_compression, 100.0 * c.rate_change_tension);
  if (!c.note.empty()) o << "  NOTE: " << c.note << "\n";
  o << "  wrote";
  for (const std::string& f : files) o << " " << f;
  o << "\n";
}

}  // namespace

calibrate::Calibration calibrate_journalled(const calibrate::Mix& mix, const std::string& mix_path,
                                            calibrate::CalibrationOptions options, const std::string& journal_path) {
  // Finished virtual tests go to the journal as they end; a rerun after an interruption
  // recalls them and goes on from there. The caller removes it once the calibration is written.
  std::unique_ptr<calibrate::LabJournal> journal;
  try {
    journal = std::make_unique<calibrate::LabJournal>(journal_path);
  } catch (const std::runtime_error& e) {
    throw InputError(e.what());
  }
  if (journal->loaded() > 0)
    std::fprintf(stderr, "resuming: %zu finished virtual tests in %s are recalled, not run again\n", journal->loaded(),
                 journal_path.c_str());
  options.journal = journal.get();
  try {
    return calibrate::calibrate(mix, options);
  } catch (const InputError& e) {
    // e.g. gravel larger than the specimen: at the mix file's key. The specimen's packing is
    // built from `gravel`, its size from `specimen` (mix_file.cpp).
    rethrow_located(Node::load_file(mix_path), e,
                    {{"structure.packing", "gravel"}, {"packing", "gravel"}, {"structure", "specimen"}});
  } catch (const std::invalid_argument& e) {
    throw InputError(mix_path + ": " + e.what());
  }
}

std::vector<std::string> write_calibration(const calibrate::Calibration& c, const calibrate::CalibrationOptions& options,
                                           const std::string& material_path) {
  const std::string stem = stem_of(material_path);
  const std::string csv = stem + ".curves.csv", h5 = stem + ".curves.h5";
  // The paths were checked before the calibration: what fails now is the disk.
  try {
    calibrate::write_curves_csv(csv, c);
    calibrate::write_curves_h5(h5, c);
    CalibrationRecord run;
    run.threads = options.threads;
    run.strength_tolerance = options.strength_tolerance;
    run.modulus_tolerance = options.modulus_tolerance;
    const MaterialFile file = material_file_from(
        c, run,
        {std::filesystem::path(csv).filename().string(), std::filesystem::path(h5).filename().string()});
    write_material_file(material_path, file);
  } catch (const std::runtime_error& e) {
    throw OutputFailed(e.what());
  }
  return {material_path, csv, h5};
}

namespace {

// Every file `mdem calibrate -o OUTPUT` writes, checked before the mix is even read: a refusal
// after an hour of virtual tests would waste the hour.
void check_calibration_outputs(const CalibrateArgs& args) {
  const std::string stem = stem_of(args.output);
  check_output("-o", args.output, OutputKind::material, {args.mix}, args.force);
  check_output("-o", stem + ".curves.csv", OutputKind::curves_csv, {args.mix}, args.force);
  check_output("-o", stem + ".curves.h5", OutputKind::curves_h5, {args.mix}, args.force);
  // The journal of an interrupted calibration is resumed, never refused; but not a device.
  struct stat st {};
  const std::string journal = stem + ".journal";
  if (::stat(journal.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
    throw InputError("-o " + args.output + ": its journal " + journal + " is not a regular file; not touching it");
}

}  // namespace

namespace {

// Disk full (or an I/O error) while journalling or writing: exit 5, as `mdem run`. The journal
// keeps every test finished before, so the same command continues once there is room.
int output_failed(const std::string& what, const CalibrateArgs& args) {
  std::cerr << "mdem calibrate: output failed: " << what << "\n  Free some space (or fix the disk), then run the "
            << "same command again: the finished virtual tests in " << stem_of(args.output)
            << ".journal are recalled.\n";
  return 5;
}

}  // namespace

int calibrate_command(const CalibrateArgs& args) {
  check_calibration_outputs(args);
  // Two calibrations to one -o would share (and corrupt) one journal.
  const OutputLock lock(stem_of(args.output) + ".lock", args.output, "calibrate");
  check_calibration_outputs(args);  // the other one may have finished just before the lock
  calibrate::Mix mix = load_mix_file(args.mix);
  if (args.seeds > 0) {
    mix.seeds.clear();
    for (int k = 1; k <= args.seeds; ++k) mix.seeds.push_back(static_cast<uint64_t>(k));
  }
  if (mix.name.empty()) mix.name = std::filesystem::path(stem_of(args.mix)).filename().string();
  calibrate::CalibrationOptions options;
  options.threads = args.threads > 0 ? args.threads : solver::usable_cores().count;
  if (isatty(fileno(stderr)))
    options.progress = [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); };
  // NAME.journal: removed once the calibration is written.
  const std::string journal_path = stem_of(args.output) + ".journal";
  calibrate::Calibration c;
  std::vector<std::string> written;
  try {
    c = calibrate_journalled(mix, args.mix, options, journal_path);
    written = write_calibration(c, options, args.output);
  } catch (const InputError&) {
    throw;
  } catch (const std::system_error& e) {  // the journal (LabJournal::record)
    return output_failed(e.what(), args);
  } catch (const OutputFailed& e) {
    return output_failed(e.what(), args);
  }
  std::error_code ignored;
  std::filesystem::remove(journal_path, ignored);
  summary(std::cout, c, options.threads, written);
  return !c.reached && args.strict ? 1 : 0;
}

}  // namespace mdem::app
