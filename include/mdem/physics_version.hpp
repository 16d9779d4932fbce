// The version of the physics: part of the key of every cached calibration (app/material_cache.hpp),
// so that a material calibrated under one set of force laws is never reused under another.
#pragma once

namespace mdem {

// Change this whenever a law in solver/laws (or anything else a virtual lab test's result
// depends on) changes: every cached on-the-fly calibration then becomes stale and is redone.
inline constexpr int kPhysicsVersion = 1;

}  // namespace mdem
