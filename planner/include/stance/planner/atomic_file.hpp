#pragma once
#include <string>

namespace stance::planner {

/// Writes `text` to a temporary file beside `path` (rename() stays on one file system),
/// flushes it to disk and renames it over `path`: readers see the old file or the whole
/// new one, never a part. Used for plans, viewer pages and figures.
/// Throws std::runtime_error naming `path`; the temporary file is removed on failure.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace stance::planner
