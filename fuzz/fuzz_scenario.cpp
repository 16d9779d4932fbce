// libFuzzer harness for the scenario loader (app/scenario.hpp, load_scenario_text): YAML text → Model.
//
// Design note: the loader builds the structure and samples the ground motion, so an input may
// honestly ask for 10^8 discs or 10^10 samples and take minutes and gigabytes; that is work
// asked for, not a bug. Before calling the loader, the harness estimates the discs and samples
// the text asks for and skips the input when the estimate is large but plausible
// (kMaxDiscs … kAbsurd, kMaxSamples … kAbsurd). Requests beyond kAbsurd (10^12 and more, inf,
// overflow bait such as nx = 2^62) still go to the loader: it must reject them with an
// InputError instead of attempting the allocation. The harness also skips inputs that name
// a device, a FIFO, /proc or /sys, a file over 1 MB or a *.mix.yaml (calibrated on the fly) as a
// path: reading /dev/zero forever is what the user asked for. MDEM_FUZZ_NO_GUARD=1 turns both guards off (for reproductions).
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

#include "app/scenario.hpp"
#include "app/units.hpp"
#include "fuzz_common.hpp"

namespace {

namespace fs = std::filesystem;
using mdem::app::Dimension;

// Stands for the file in messages; relative paths in the input resolve against its folder,
// so the bundled scenarios' "../../materials/…" and "../../records/data/…" work as seeds.
const std::string kName = MDEM_SOURCE_DIR "/scenarios/paper/fuzz-input.yaml";

constexpr double kMaxDiscs = 20000;    // a few seconds of packing under ASan at most
constexpr double kMaxSamples = 2e6;    // 16 MB per array of the ground motion
constexpr double kAbsurd = 1e12;       // no honest input asks for this: the loader must say no
constexpr int kMaxVisits = 20000;      // YAML nodes the guard looks at (aliases can multiply them)
constexpr uintmax_t kMaxFileBytes = 1 << 20;

std::optional<double> quantity(const YAML::Node& n, Dimension d) {
  if (!n || !n.IsScalar()) return std::nullopt;
  try {
    return mdem::app::parse_quantity(n.Scalar(), d);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::optional<double> number(const YAML::Node& n) {
  if (!n || !n.IsScalar()) return std::nullopt;
  const std::string& s = n.Scalar();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0') return std::nullopt;
  return v;
}

YAML::Node child(const YAML::Node& map, const char* key) {
  if (!map || !map.IsMap()) return YAML::Node();
  for (const auto& kv : map)
    if (kv.first.IsScalar() && kv.first.Scalar() == key) return kv.second;
  return YAML::Node();
}

double length_or(const YAML::Node& map, const char* key, double fallback) {
  const auto v = quantity(child(map, key), Dimension::length);
  return v && *v > 0 ? *v : fallback;
}

// Deeper than kMaxDepth the guard's walks stop (a recursive alias is infinitely deep, and the
// visit budget alone let it overflow the stack under ASan first); the loader refuses such a
// document itself ("nested too deeply" below 100 levels, app/yaml_reader.cpp).
constexpr int kMaxDepth = 64;

// Smallest diameter named anywhere in the structure (packing, ground, rebars); 0 if none.
void smallest_diameter(const YAML::Node& n, double& d, int& visits, int depth = 0) {
  if (!n || ++visits > kMaxVisits || depth > kMaxDepth) return;
  if (n.IsMap()) {
    for (const auto& kv : n) {
      if (kv.first.IsScalar() && kv.first.Scalar().find("diameter") != std::string::npos)
        if (const auto v = quantity(kv.second, Dimension::length); v && *v > 0) d = d > 0 ? std::min(d, *v) : *v;
      smallest_diameter(kv.second, d, visits, depth + 1);
    }
  } else if (n.IsSequence()) {
    for (const auto& item : n) smallest_diameter(item, d, visits, depth + 1);
  }
}

// Discs the `structure:` map asks for, from its extents (template defaults where not given).
double discs_asked(const YAML::Node& s) {
  const YAML::Node kind = child(s, "template");
  if (!kind || !kind.IsScalar()) return 0;
  const std::string t = kind.Scalar();
  if (t == "block") {
    const auto nx = number(child(s, "nx")), nz = number(child(s, "nz"));
    return nx && nz ? std::abs(*nx) * (std::abs(*nz) + 2) : 0;
  }
  double d = 0;
  int visits = 0;
  smallest_diameter(s, d, visits);
  if (!(d > 0)) return 0;
  double w = 0, h = 0;
  if (t == "specimen") w = length_or(s, "width", 0.1), h = length_or(s, "height", 0.2);
  else if (t == "frame")
    w = length_or(s, "span", 3.0) + 2 * length_or(s, "footing_overhang", 0.2),
    h = length_or(s, "height", 3.0) + length_or(s, "footing_height", 0.2);
  else if (t == "wall") w = length_or(s, "width", 3.0), h = length_or(s, "height", 2.4);
  else if (t == "framed_wall") w = length_or(s, "span", 3.6), h = length_or(s, "height", 3.0);
  else if (t == "rc_pier") w = length_or(s, "width", 1.0), h = length_or(s, "height", 3.0);
  else return 0;
  const double margin = length_or(child(s, "ground"), "margin", 0.1);
  const double platen_rows = std::abs(number(child(s, "platen_rows")).value_or(2));
  const double ww = w + 2 * margin + 2 * d;
  // Lattice: a disc per 0.87·d²; 12 rows of supports at most (ground ≤ 10, platens 2 + 2).
  return ww * (h + 12 * d) / (0.8 * d * d) + 2 * platen_rows * ww / d;
}

// Samples the ground motion asks for: generated (sine, impulse) and resampled for the solver.
void samples_asked(const YAML::Node& g, double& generated, double& prepared) {
  generated = prepared = 0;
  const YAML::Node kind = child(g, "kind");
  if (!kind || !kind.IsScalar()) return;
  const double start = quantity(child(g, "start"), Dimension::time).value_or(0);
  double length = 0, dt = 0;
  if (kind.Scalar() == "sine") {
    const auto period = quantity(child(g, "period"), Dimension::time);
    if (!period || !(*period > 0)) return;
    dt = *period / 400;
    if (const auto c = number(child(g, "cycles"))) length = std::abs(*c) * *period;
    else length = std::abs(quantity(child(g, "duration"), Dimension::time).value_or(0));
    if (const auto r = number(child(g, "ramp_cycles"))) length = std::max(length, std::abs(*r) * *period);
    generated = length / dt;
  } else if (kind.Scalar() == "impulse") {
    length = std::abs(quantity(child(g, "duration"), Dimension::time).value_or(0));
    dt = length / 100;
    generated = 100;
  } else if (kind.Scalar() == "record") {
    // Bundled records are ≤ 10^4 rows; an explicit dt stretches a single-column file.
    dt = std::abs(quantity(child(g, "dt"), Dimension::time).value_or(0.01));
    length = 1e5 * dt;
    // `resample` makes up to 100× the rows (the reader refuses more); the seeds' files span
    // at most 100 s.
    if (const auto r = quantity(child(g, "resample"), Dimension::time); r && *r > 0) {
      dt = *r;
      length = 100;
      generated = std::min(1e6, length / dt);
    }
  }
  if (dt > 0) prepared = (std::abs(start) + length) / std::min(dt, 1e-3);
}

bool plausible_but_big(double n, double limit) { return n > limit && n < kAbsurd; }

// A path-like scalar that names something the loader should not be asked to read.
bool names_a_bad_file(const std::string& s) {
  if (s.empty() || s.size() > 1024 || s.find('\0') != std::string::npos) return false;
  std::error_code ec;
  const fs::path p = fs::path(s).is_absolute() ? fs::path(s) : fs::path(kName).parent_path() / s;
  const fs::file_status st = fs::status(p, ec);
  if (ec || !fs::exists(st)) return false;
  const std::string canonical = fs::weakly_canonical(p, ec).string();
  for (const char* root : {"/proc", "/sys", "/dev", "/run"})
    if (canonical.rfind(root, 0) == 0) return true;
  if (fs::is_directory(st)) return false;
  if (!fs::is_regular_file(st)) return true;
  // A mix.yaml as a material is calibrated on the fly: minutes of work asked for, and a write
  // to the user's cache (app/material_cache.hpp).
  if (p.filename().string().size() > 9 && p.filename().string().ends_with(".mix.yaml")) return true;
  return fs::file_size(p, ec) > kMaxFileBytes;
}

bool any_bad_file(const YAML::Node& n, int& visits, int depth = 0) {
  if (!n || ++visits > kMaxVisits || depth > kMaxDepth) return false;
  if (n.IsScalar()) return names_a_bad_file(n.Scalar());
  if (n.IsMap()) {
    for (const auto& kv : n)
      if (any_bad_file(kv.first, visits, depth + 1) || any_bad_file(kv.second, visits, depth + 1)) return true;
  } else if (n.IsSequence()) {
    for (const auto& item : n)
      if (any_bad_file(item, visits, depth + 1)) return true;
  }
  return false;
}

bool skip(const std::string& text) {
  static const bool guard = [] {
    const char* v = std::getenv("MDEM_FUZZ_NO_GUARD");
    return !(v && *v && std::string(v) != "0");
  }();
  if (!guard) return false;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const std::exception&) {
    return false;  // the loader's own parse will say what is wrong
  }
  int visits = 0;
  if (any_bad_file(root, visits)) return true;
  if (plausible_but_big(discs_asked(child(root, "structure")), kMaxDiscs)) return true;
  double generated = 0, prepared = 0;
  samples_asked(child(child(root, "load"), "ground_motion"), generated, prepared);
  // Above 5e7 prepared samples prepare_support_motion refuses before allocating: let it.
  return plausible_but_big(generated, kMaxSamples) || (prepared > kMaxSamples && prepared <= 5e7);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  if (skip(text)) {
    if (mdem::fuzz::verbose()) std::fprintf(stderr, "skipped by the size/path guard\n");
    return -1;  // -1: libFuzzer keeps it out of the corpus
  }
  mdem::fuzz::expect_input_error_only("load_scenario_text",
                                      [&] { (void)mdem::app::load_scenario_text(text, kName); });
  return 0;
}
