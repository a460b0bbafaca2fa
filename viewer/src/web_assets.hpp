#pragma once
// The page template and the bundled script (three.js + viewer/web/src), embedded at
// build time by cmake/EmbedFile.cmake from viewer/web.
#include <string_view>

namespace stance::viewer {

std::string_view pageTemplate();  // viewer/web/src/page.html
std::string_view viewerScript();  // viewer/web/dist/viewer.js

}  // namespace stance::viewer
