#pragma once
// A real plan file without planning: the sit_glass scenario's start posture and
// contacts, written by formats::writePlanJson (so held_tools names the glass), and
// the same posture 0.3 m further on with the glass hand's contact created there.
#include <string>
#include "stance/formats/plan_file.hpp"

namespace stance::viewer::testing {

// Writes the plan to `path` and returns it.
std::string writeGlassPlan(const std::string& path);

}  // namespace stance::viewer::testing
