# The viewer's page (viewer/, docs/viewer.md): esbuild bundles viewer/src into one script and one
# style sheet at build time (never at configure time), cmake/embed_viewer.cmake puts them into the
# page and the page into a generated .cpp. Sets JAMSIM_VIEWER_SOURCE to that .cpp, or to
# app/view/no_viewer.cpp when Node.js or the packages of `npm ci` (scripts/setup.sh) are missing:
# jamsim then builds, and `jamsim view` says that the viewer was not built. -DJAMSIM_VIEWER=OFF
# builds without it on purpose.
option(JAMSIM_VIEWER "Build the page of jamsim view (needs Node.js, and npm ci in viewer/)" ON)
set(_viewer ${CMAKE_SOURCE_DIR}/viewer)
set(_gen ${CMAKE_BINARY_DIR}/generated/viewer)
find_program(JAMSIM_NODE node)
set(_esbuild ${_viewer}/node_modules/.bin/esbuild)
if(JAMSIM_VIEWER AND JAMSIM_NODE AND EXISTS ${_esbuild}
   AND EXISTS ${_viewer}/node_modules/uplot/package.json)
  file(GLOB _viewer_sources CONFIGURE_DEPENDS ${_viewer}/src/*.js ${_viewer}/src/*.css)
  add_custom_command(
    OUTPUT ${_gen}/viewer.js ${_gen}/viewer.css
    COMMAND ${_esbuild} src/main.js --bundle --minify --format=iife --target=es2020
            --log-level=warning --outfile=${_gen}/viewer.js
    DEPENDS ${_viewer_sources} ${_viewer}/package-lock.json
    WORKING_DIRECTORY ${_viewer}
    COMMENT "Bundling the viewer (esbuild)"
    VERBATIM)
  add_custom_command(
    OUTPUT ${_gen}/viewer_page.cpp
    COMMAND ${CMAKE_COMMAND} -DTEMPLATE=${_viewer}/src/page.html -DJS=${_gen}/viewer.js
            -DCSS=${_gen}/viewer.css -DOUT=${_gen}/viewer_page.cpp
            -P ${CMAKE_SOURCE_DIR}/cmake/embed_viewer.cmake
    DEPENDS ${_gen}/viewer.js ${_gen}/viewer.css ${_viewer}/src/page.html
            ${CMAKE_SOURCE_DIR}/cmake/embed_viewer.cmake
    COMMENT "Embedding the viewer's page"
    VERBATIM)
  set(JAMSIM_VIEWER_SOURCE ${_gen}/viewer_page.cpp)
  message(STATUS "jamsim: viewer ON (${JAMSIM_NODE}, esbuild in viewer/node_modules)")
else()
  set(JAMSIM_VIEWER_SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/view/no_viewer.cpp)
  message(STATUS "jamsim: viewer OFF (JAMSIM_VIEWER=OFF, no node, or no viewer/node_modules: run "
                 "scripts/setup.sh); "
                 "`jamsim view` will say that it was not built")
endif()
