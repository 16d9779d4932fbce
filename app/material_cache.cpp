// On-the-fly calibration of a mix.yaml material and its cache (see material_cache.hpp).
#include "app/material_cache.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/calibrate_command.hpp"
#include "app/mix_file.hpp"
#include "app/output_path.hpp"
#include "mdem/hash.hpp"
#include "mdem/input_error.hpp"
#include "mdem/physics_version.hpp"

namespace mdem::app {
namespace {

namespace fs = std::filesystem;

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": file not found");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

double mix_mean_diameter(const calibrate::Mix& mix) {
  return mix.specimen.triangular ? mix.specimen.diameter : mix.specimen.sizes.mean();
}

std::string mm(double m) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.4g mm", m * 1e3);
  return buf;
}

std::string describe(const structures::PackingSpec& p) {
  if (p.kind == structures::PackingKind::triangular) return "a triangular lattice of " + mm(p.diameter) + " discs";
  std::string s = "a random packing of " + mm(p.sizes.smallest()) + " to " + mm(p.sizes.largest()) + " discs (mean " +
                  mm(p.sizes.mean()) + ")";
  if (!p.sizes.grading_diameter.empty()) s += " by its sieve curve";
  return s;
}

// An exclusive lock on <cache>/<key>.lock for as long as it lives: two runs that need the same
// entry do not calibrate into one journal; the second waits, then finds the entry made.
class EntryLock {
 public:
  EntryLock(const fs::path& path, const std::function<void(const std::string&)>& say) {
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw InputError(path.string() + ": cannot create the cache lock (is the cache folder writable?)");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      say("waiting for another mdem run that is making the same material (" + path.string() + ")");
      ::flock(fd_, LOCK_EX);
    }
  }
  ~EntryLock() { ::close(fd_); }  // closing releases the lock
  EntryLock(const EntryLock&) = delete;
  EntryLock& operator=(const EntryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace

std::string default_cache_dir() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && *xdg && fs::path(xdg).is_absolute()) return (fs::path(xdg) / "mdem").string();
  const char* home = std::getenv("HOME");
  if (home && *home) return (fs::path(home) / ".cache" / "mdem").string();
  throw InputError("a mix.yaml material needs a cache folder: set XDG_CACHE_HOME or HOME");
}

calibrate::Mix mix_for_packing(const calibrate::Mix& mix, const structures::PackingSpec& member) {
  calibrate::Mix out = mix;
  const double scale = member.typical() / mix_mean_diameter(mix);
  out.specimen.width = mix.specimen.width * scale;
  out.specimen.height = mix.specimen.height * scale;
  if (member.kind == structures::PackingKind::triangular) {
    out.specimen.triangular = true;
    out.specimen.diameter = member.diameter;
    out.specimen.sizes = structures::SizeDistribution::uniform(member.diameter, member.diameter);
  } else {
    out.specimen.triangular = false;
    out.specimen.diameter = 0.0;
    out.specimen.sizes = member.sizes;
  }
  return out;
}

uint64_t cache_key(const std::string& mix_text, const structures::PackingSpec& member) {
  Hasher h;
  h.value(static_cast<int32_t>(kPhysicsVersion));
  h.text(mix_text);
  const bool lattice = member.kind == structures::PackingKind::triangular;
  h.value(static_cast<uint8_t>(lattice ? 1 : 2));
  const double d = member.typical();
  h.value(d);
  if (!lattice) {
    h.value(member.sizes.min_diameter / d);
    h.value(member.sizes.max_diameter / d);
    std::vector<double> relative;
    for (double g : member.sizes.grading_diameter) relative.push_back(g / d);
    h.array(relative);
    h.array(member.sizes.grading_passing);
  }
  return h.digest();
}

CachedMaterial cached_mix_material(const std::string& mix_path, const structures::PackingSpec& member,
                                   const std::string& cache_dir, int threads,
                                   const std::function<void(const std::string&)>& note) {
  const std::string text = read_bytes(mix_path);
  calibrate::Mix mix = load_mix_file(mix_path);  // located errors in the mix file
  if (mix.name.empty()) mix.name = fs::path(mix_path).filename().string();
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(cache_key(text, member)));
  const fs::path root = cache_dir.empty() ? fs::path(default_cache_dir()) : fs::path(cache_dir);
  const fs::path entry = root / hex, partial = root / (std::string(hex) + ".partial");
  const std::string material = (entry / "material.yaml").string();
  const auto say = [&](const std::string& s) {
    if (note) note(s);
  };

  CachedMaterial out;
  // Only a renamed (complete) entry is trusted; a .partial folder holds at most a journal.
  const auto cached = [&] {
    out.file = load_material_file(material);
    out.path = material;
    say("using cached material " + material + " (" + mix_path + " calibrated on " + describe(member) + ")");
    return out;
  };
  if (fs::exists(material)) return cached();
  std::error_code ec;
  fs::create_directories(root, ec);
  if (ec) throw InputError(root.string() + ": cannot create the cache folder (" + ec.message() + ")");
  const EntryLock lock(root / (std::string(hex) + ".lock"), say);
  if (fs::exists(material)) return cached();  // made by the run we waited for

  const calibrate::Mix at = mix_for_packing(mix, member);
  // Discs per specimen ≈ φ·W·H / (π d²/4); about 25 virtual tests per seed (the bundled C30 mix:
  // 125 for 5 seeds), each some 3.5 ms per disc on one core (C30: 180 s for 125 tests on ~410 discs).
  const double d = member.typical();
  const double phi = member.kind == structures::PackingKind::triangular ? 0.907 : 0.82;
  const double discs = phi * at.specimen.width * at.specimen.height / (M_PI / 4.0 * d * d);
  const double tests = 25.0 * static_cast<double>(at.seeds.size());
  const double seconds = tests * discs * 3.5e-3 / std::max(1, threads);
  char estimate[200];
  std::snprintf(estimate, sizeof estimate,
                "about %.0f virtual tests on ~%.0f discs each, roughly %.0f s on %d thread(s)", tests, discs,
                std::max(1.0, seconds), std::max(1, threads));
  fs::create_directories(partial, ec);
  if (ec) throw InputError(partial.string() + ": cannot create the cache folder (" + ec.message() + ")");
  say("calibrating " + mix_path + " on " + describe(member) + " (specimen " + mm(at.specimen.width) + " x " +
      mm(at.specimen.height) + ", " + std::to_string(at.seeds.size()) + " seed(s)): " + estimate + "; cached in " +
      entry.string());

  calibrate::CalibrationOptions options;
  options.threads = std::max(1, threads);
  if (isatty(fileno(stderr)))
    options.progress = [](const std::string& s) { std::fprintf(stderr, "%s\n", s.c_str()); };
  const std::string journal = (partial / "calibration.journal").string();
  const calibrate::Calibration c = calibrate_journalled(at, mix_path, options, journal);
  try {
    write_calibration(c, options, (partial / "material.yaml").string());
  } catch (const OutputFailed& e) {
    throw InputError(entry.string() + ": cannot write the cache entry (" + e.what() + ")");
  }
  {
    std::ofstream r(partial / "request.txt");
    r << "mix: " << fs::absolute(mix_path).lexically_normal().string() << "\npacking: " << describe(member)
      << "\nphysics_version: " << kPhysicsVersion << "\nkey: " << hex << "\n";
  }
  fs::remove(journal, ec);
  fs::rename(partial, entry, ec);
  if (ec) {
    // Another run finished the same entry first: use it; else the cache cannot be written.
    if (!fs::exists(material))
      throw InputError(entry.string() + ": cannot write the cache entry (" + ec.message() + ")");
    fs::remove_all(partial, ec);
  }
  out.file = load_material_file(material);
  out.path = material;
  out.calibrated = true;
  say("calibrated in " + std::to_string(static_cast<long long>(std::lround(c.wall_time))) + " s; cached as " + material);
  return out;
}

}  // namespace mdem::app
