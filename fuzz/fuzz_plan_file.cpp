// libFuzzer target: the plan reader (stance view, export, simulate). Any input ends
// in a plan or a std::runtime_error naming the file and field; every number read is
// finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "stance/formats/plan_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const stance::formats::PlanFile plan = stance::formats::parsePlanText(text, "fuzz.json");
    for (const stance::formats::PlanFileNode& node : plan.nodes) {
      if (!node.q.allFinite() || !std::isfinite(node.potential)) __builtin_trap();
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
