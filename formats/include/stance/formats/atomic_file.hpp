#pragma once
/// @file
/// Files written whole: a plan, a viewer page, a figure, a CSV export.
#include <string>

namespace stance::formats {

/// Writes `text` to a temporary file beside `path` (rename() stays on one file system),
/// flushes it to disk and renames it over `path`: readers see the old file or the whole
/// new one, never a part. Used for plans, viewer pages and figures.
/// Throws std::runtime_error naming `path`; the temporary file is removed on failure.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace stance::formats
