// mix.yaml: what a user knows about a mix (E, ν, ρ, strengths, gravel) → calibrate::Mix
// (docs/input-format.md, "mix.yaml"). Every error is one located line (mdem::InputError).
#pragma once
#include <string>

#include "calibrate/calibrate.hpp"

namespace mdem::app {

calibrate::Mix load_mix_file(const std::string& path);
// The same from text; `name` stands for the file in messages.
calibrate::Mix parse_mix(const std::string& text, const std::string& name);

}  // namespace mdem::app
