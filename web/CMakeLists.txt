# The 3D view's web assets (docs/viewer.md). At build time: `npm ci` installs three and esbuild
# from package-lock.json, esbuild bundles viewer.js with three into one minified script, and
# embed.cmake turns the bundle and viewer.html into a C++ source. The library salto_viewer holds
# them and is linked into the salto command, which so needs no files at run time. Without npm at
# configure time, salto_viewer holds empty assets and `salto simulate --html` says so.
#
# Everything npm and esbuild write stays in this build folder (node_modules too), so that several
# build folders of one source tree never race on the same files.

find_program(SALTO_NPM npm)
find_program(SALTO_NPX npx)
find_program(SALTO_NODE NAMES node nodejs)
option(SALTO_BUILD_VIEWER "Embed the 3D view (needs node and npm, and the npm registry at build time)" ON)

set(work ${CMAKE_CURRENT_BINARY_DIR})
if(SALTO_BUILD_VIEWER AND SALTO_NPM AND SALTO_NPX AND SALTO_NODE)
  message(STATUS "salto: 3D view (--html) with ${SALTO_NPM}")
  # npm ci runs again only when the lock file changes; it replaces node_modules as a whole
  add_custom_command(
    OUTPUT ${work}/npm-ci.stamp
    COMMAND ${CMAKE_COMMAND} -E copy_if_different
            ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
            ${work}
    COMMAND ${CMAKE_COMMAND} -E env npm_config_update_notifier=false
            ${SALTO_NPM} ci --no-audit --no-fund --loglevel=error
    COMMAND ${CMAKE_COMMAND} -E touch ${work}/npm-ci.stamp
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/package.json ${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json
    WORKING_DIRECTORY ${work}
    COMMENT "npm ci: three and esbuild for the 3D view"
    VERBATIM)
  # viewer.js is copied next to node_modules so that esbuild resolves its imports there
  add_custom_command(
    OUTPUT ${work}/viewer.bundle.js
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/viewer.js ${work}
    COMMAND ${SALTO_NPX} --no-install esbuild viewer.js --bundle --minify --format=iife
            --log-level=warning --outfile=viewer.bundle.js
    DEPENDS ${work}/npm-ci.stamp ${CMAKE_CURRENT_SOURCE_DIR}/viewer.js
    WORKING_DIRECTORY ${work}
    COMMENT "esbuild: bundling the 3D view"
    VERBATIM)
  add_custom_command(
    OUTPUT ${work}/viewer_assets.cpp
    COMMAND ${CMAKE_COMMAND} -DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/viewer.html
            -DSCRIPT=${work}/viewer.bundle.js -DOUTPUT=${work}/viewer_assets.cpp
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
    DEPENDS ${work}/viewer.bundle.js ${CMAKE_CURRENT_SOURCE_DIR}/viewer.html
            ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
    COMMENT "embedding the 3D view in the salto command"
    VERBATIM)
  add_library(salto_viewer STATIC ${work}/viewer_assets.cpp)
else()
  message(STATUS "salto: npm or node not found, or SALTO_BUILD_VIEWER off: "
                 "salto simulate --html is not built")
  add_library(salto_viewer STATIC viewer_assets_stub.cpp)
endif()
target_include_directories(salto_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# linked into salto_app (the root CMakeLists.txt), which holds apps/html_view.cpp
