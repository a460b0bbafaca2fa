#pragma once
#include <string>

namespace stance::viewer {

// Writes `text` to a temporary file beside `path`, flushes it to disk and renames
// it over `path`: readers see the old file or the whole new one, never a part.
// Throws std::runtime_error naming `path`; the temporary file is removed on failure.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace stance::viewer
