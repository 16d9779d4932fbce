// A mix.yaml as a member's material: `mdem run` calibrates the mix for the packing and disc size
// the member uses, on the fly, and keeps the result in a content-addressed cache
// (docs/calibration.md, "On-the-fly calibration"; docs/input-format.md, "scenario.yaml").
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "app/material_file.hpp"
#include "calibrate/calibrate.hpp"
#include "structures/templates.hpp"

namespace mdem::app {

// $XDG_CACHE_HOME/mdem when XDG_CACHE_HOME is set and absolute, else $HOME/.cache/mdem.
std::string default_cache_dir();

// The mix a member of packing `member` calibrates on: the mix's own properties and seeds, its
// gravel replaced by the member's packing (the lattice diameter, or the member's sizes), and its
// specimen scaled by (member mean diameter) / (mix mean diameter), so that it keeps the mix's
// width and height in disc diameters. The thickness stays the mix's (springs scale with it).
calibrate::Mix mix_for_packing(const calibrate::Mix& mix, const structures::PackingSpec& member);

// The cache key: XXH3-64 of kPhysicsVersion, the mix file's bytes, the packing kind, the member's
// mean disc diameter and its grading relative to that diameter.
uint64_t cache_key(const std::string& mix_text, const structures::PackingSpec& member);

struct CachedMaterial {
  MaterialFile file;      // as calibrated, at the member's packing and disc size
  std::string path;       // its material.yaml in the cache
  bool calibrated = false;  // made now (false: found in the cache)
};

// The material of `mix_path` calibrated for `member`: the cached entry <cache_dir>/<key>/ when
// there is one, else a calibration (journal in <cache_dir>/<key>.partial/, which an interrupted
// run resumes), written there and renamed to <key>/ once complete. <key>.lock keeps two runs from
// calibrating the same entry at once (the second waits, then uses the first's). `note` receives one line
// saying which cached material is used, or what is being calibrated and roughly how long it takes.
CachedMaterial cached_mix_material(const std::string& mix_path, const structures::PackingSpec& member,
                                   const std::string& cache_dir, int threads,
                                   const std::function<void(const std::string&)>& note);

}  // namespace mdem::app
