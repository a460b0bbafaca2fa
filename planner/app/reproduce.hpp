#pragma once
// `stance reproduce`: the paper's two experiments (section V), each without and with
// per-body potential fields, printed and written as a Markdown table beside the
// paper's figures.
#include <string>
#include <vector>

namespace stance::app {

int reproduce(const std::vector<std::string>& args);

}  // namespace stance::app
