# The dashboard (ground/web/README.md): esbuild bundles src/ into ${CMAKE_CURRENT_BINARY_DIR}/dist,
# the page `gondola ground` serves unless --web-root says otherwise. Needs node and
# ground/web/node_modules (scripts/install-deps.sh runs `npm ci` here); without node the C++ build
# goes on and the server has no page to serve.
set(GONDOLA_WEB_DIST "${CMAKE_CURRENT_BINARY_DIR}/dist" CACHE INTERNAL "the bundled dashboard: gondola ground's default --web-root")

find_program(GONDOLA_NODE node)
if(NOT GONDOLA_NODE)
  message(WARNING "node not found: the dashboard (ground/web) is not built; run scripts/install-deps.sh")
  return()
endif()
if(NOT EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/node_modules/esbuild")
  message(WARNING "ground/web/node_modules is missing: the dashboard build will fail until `npm ci` ran there (scripts/install-deps.sh)")
endif()

file(GLOB GONDOLA_WEB_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*")
set(GONDOLA_WEB_OUTPUTS "${GONDOLA_WEB_DIST}/index.html" "${GONDOLA_WEB_DIST}/app.js" "${GONDOLA_WEB_DIST}/app.css"
  "${GONDOLA_WEB_DIST}/uPlot.min.css")
add_custom_command(
  OUTPUT ${GONDOLA_WEB_OUTPUTS}
  COMMAND "${GONDOLA_NODE}" "${CMAKE_CURRENT_SOURCE_DIR}/build.mjs" --out "${GONDOLA_WEB_DIST}"
  DEPENDS ${GONDOLA_WEB_SOURCES} "${CMAKE_CURRENT_SOURCE_DIR}/build.mjs" "${CMAKE_CURRENT_SOURCE_DIR}/package-lock.json"
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
  COMMENT "Bundling the dashboard (ground/web) into ${GONDOLA_WEB_DIST}"
  VERBATIM)
add_custom_target(gondola_web ALL DEPENDS ${GONDOLA_WEB_OUTPUTS})

# The page's own logic that needs no browser (the plots' decimation, what counts as stale); the
# browser test itself runs from tests/integration/ground_station_test.cpp against a deployment.
add_test(NAME ground_web_unit COMMAND "${GONDOLA_NODE}" --test test/decimate.test.mjs test/freshness.test.mjs
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
