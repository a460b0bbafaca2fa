# The plan viewer (`stance view`): C++ computes the scene by
# forward kinematics; the page (viewer/web) draws it with three.js, bundled by
# esbuild and embedded into the library, so every HTML written is self-contained.
find_package(nlohmann_json 3.10 REQUIRED)
find_program(STANCE_NODE node)
set(web ${CMAKE_CURRENT_SOURCE_DIR}/web)

if(NOT STANCE_NODE)
  message(FATAL_ERROR "stance viewer: Node.js not found; it bundles three.js into the viewer. "
                      "Run scripts/install-deps.sh (apt-get install nodejs npm).")
endif()
# The npm packages (three, esbuild, playwright-core) are pinned by package-lock.json;
# scripts/install-deps.sh runs `npm ci`, and so does this when they are missing.
if(NOT EXISTS ${web}/node_modules/three/package.json OR NOT EXISTS ${web}/node_modules/esbuild/package.json)
  find_program(STANCE_NPM npm)
  if(NOT STANCE_NPM)
    message(FATAL_ERROR "stance viewer: npm not found and ${web}/node_modules is missing. "
                        "Run scripts/install-deps.sh.")
  endif()
  message(STATUS "stance viewer: npm ci in ${web}")
  execute_process(COMMAND ${STANCE_NPM} ci --no-audit --no-fund WORKING_DIRECTORY ${web} RESULT_VARIABLE npm_result)
  if(NOT npm_result EQUAL 0)
    message(FATAL_ERROR "stance viewer: `npm ci` in ${web} failed (exit ${npm_result}); three.js and esbuild "
                        "come from the npm registry. Run scripts/install-deps.sh.")
  endif()
endif()

file(GLOB web_sources CONFIGURE_DEPENDS ${web}/src/*.js)
set(bundle ${CMAKE_CURRENT_BINARY_DIR}/viewer.js)
add_custom_command(OUTPUT ${bundle}
  COMMAND ${STANCE_NODE} ${web}/bundle.mjs ${bundle}
  DEPENDS ${web_sources} ${web}/bundle.mjs ${web}/package-lock.json
  WORKING_DIRECTORY ${web}
  COMMENT "Bundling the viewer page script with three.js (esbuild)")
set(assets ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
add_custom_command(OUTPUT ${assets}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${assets} -DPAGE=${web}/src/page.html -DSCRIPT=${bundle}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  DEPENDS ${bundle} ${web}/src/page.html ${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "Embedding the viewer page")

stance_add_module(viewer
  SOURCES
    src/support_polygon.cpp
    src/view_scene.cpp
    src/view_scene_json.cpp
    src/viewer.cpp
    ${assets}
  PUBLIC_DEPS stance::formats
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
target_include_directories(stance_viewer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

