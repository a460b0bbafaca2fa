#pragma once
/// @file
/// Text made safe inside HTML or XML, in element text and in quoted attributes.
#include <string>

namespace stance::formats {

/// Replaces & < > " by their character references.
std::string escapeMarkup(const std::string& text);

}  // namespace stance::formats
