# The plan viewer (docs/viewer.md): one self-contained HTML page per plan, a
# 3D replay (three.js) for plans with motions and a 2D schematic of the
# location graph for task-level plans.
#
# three.js comes from Debian's libjs-three (scripts/setup-debian.sh) and is
# embedded into the library at build time by tools/embed.cpp, together with
# the viewer's own script, style and page template under web/; nothing is
# vendored in the repository and nothing is fetched when a page opens.
set(LTLMP_THREE_JS /usr/share/javascript/three/three.min.js CACHE FILEPATH
    "three.js build embedded into viewer pages (Debian: libjs-three)")
set(LTLMP_THREE_ORBIT_CONTROLS /usr/share/javascript/three/examples/js/controls/OrbitControls.js
    CACHE FILEPATH "three.js OrbitControls (non-module build, Debian: libjs-three)")
foreach(f IN ITEMS ${LTLMP_THREE_JS} ${LTLMP_THREE_ORBIT_CONTROLS})
  if(NOT EXISTS ${f})
    message(FATAL_ERROR "ltlmp::viewer: ${f} not found. Install Debian's libjs-three "
            "(bash scripts/setup-debian.sh), point LTLMP_THREE_JS / LTLMP_THREE_ORBIT_CONTROLS "
            "at a three.js r111-compatible build, or configure with -DLTLMP_BUILD_VIEWER=OFF.")
  endif()
endforeach()

add_executable(ltlmp_embed tools/embed.cpp)
target_compile_features(ltlmp_embed PRIVATE cxx_std_20)

set(web ${CMAKE_CURRENT_SOURCE_DIR}/web)
set(assets_cpp ${CMAKE_CURRENT_BINARY_DIR}/assets.cpp)
add_custom_command(OUTPUT ${assets_cpp}
  COMMAND ltlmp_embed ${assets_cpp}
          three_js=${LTLMP_THREE_JS}
          orbit_controls_js=${LTLMP_THREE_ORBIT_CONTROLS}
          viewer_js=${web}/viewer.js
          viewer_css=${web}/viewer.css
          page_html=${web}/page.html
  DEPENDS ltlmp_embed ${LTLMP_THREE_JS} ${LTLMP_THREE_ORBIT_CONTROLS}
          ${web}/viewer.js ${web}/viewer.css ${web}/page.html
  COMMENT "Embedding three.js and the viewer's page into ltlmp::viewer"
  VERBATIM)

file(GLOB LTLMP_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
ltlmp_add_library(viewer
  SOURCES ${LTLMP_VIEWER_SOURCES} ${assets_cpp}
  PUBLIC_DEPS ltlmp::plan_file ltlmp::motion ltlmp::scene
  PRIVATE_DEPS ltlmp::automaton ltlmp::ltl nlohmann_json::nlohmann_json fmt::fmt)
target_include_directories(ltlmp_viewer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The generated literals are far longer than ISO C's 4095 characters (GCC
# accepts any length; -Wpedantic would still say so).
set_source_files_properties(${assets_cpp} PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
