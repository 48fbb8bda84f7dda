# The Python module `ltlmp` (docs/python.md): a package ltlmp/ holding the
# compiled _ltlmp, __init__.py, type stubs and py.typed. In the build tree
# it is ${CMAKE_BINARY_DIR}/python/ltlmp (PYTHONPATH=build/release/python);
# `cmake --install` puts it where the chosen interpreter finds packages.
#
# The interpreter: Python_EXECUTABLE if given, else Debian's /usr/bin/python3
# (the first python3 on PATH may be a pyenv shim without numpy or pytest;
# Debian's python3-* packages serve Debian's interpreter).
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the ltlmp module")
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python_FOUND)
  message(STATUS "ltlmp: Python module skipped (no Python headers: Debian's python3-dev)")
  return()
endif()
# pybind11 uses the Python found above (FindPython mode).
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "ltlmp: Python module skipped (no pybind11: Debian's pybind11-dev)")
  return()
endif()
message(STATUS "ltlmp: Python module for ${Python_EXECUTABLE} (${Python_VERSION}), pybind11 ${pybind11_VERSION}")

set(LTLMP_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/ltlmp)
file(GLOB LTLMP_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(ltlmp_python MODULE ${LTLMP_PYTHON_SOURCES})
# Unity batches (LTLMP_UNITY): the bindings share pybind11's headers.
set_target_properties(ltlmp_python PROPERTIES UNITY_BUILD ${LTLMP_UNITY} UNITY_BUILD_BATCH_SIZE ${LTLMP_UNITY_BATCH})
set_target_properties(ltlmp_python PROPERTIES
  OUTPUT_NAME _ltlmp
  LIBRARY_OUTPUT_DIRECTORY ${LTLMP_PYTHON_PACKAGE_DIR}
  CXX_VISIBILITY_PRESET hidden)
target_link_libraries(ltlmp_python PRIVATE ltlmp::planner ltlmp::sceneinit ltlmp::motion ltlmp::scene ltlmp::automaton ltlmp::ltl
                                           ltlmp::product ltlmp::search fmt::fmt ltlmp_warnings)
if(TARGET ltlmp::viewer)
  target_link_libraries(ltlmp_python PRIVATE ltlmp::viewer)
  target_compile_definitions(ltlmp_python PRIVATE LTLMP_HAVE_VIEWER=1)
else()
  target_compile_definitions(ltlmp_python PRIVATE LTLMP_HAVE_VIEWER=0)
endif()

# The pure-Python part of the package, copied beside the module on every
# build (so that edits show in the build tree's PYTHONPATH).
set(LTLMP_PYTHON_FILES __init__.py __init__.pyi py.typed)
foreach(f IN LISTS LTLMP_PYTHON_FILES)
  add_custom_command(TARGET ltlmp_python POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/ltlmp/${f} ${LTLMP_PYTHON_PACKAGE_DIR}/${f})
endforeach()

# Where `cmake --install` puts the package: the interpreter's platlib under
# CMAKE_INSTALL_PREFIX (Debian: /usr/local/lib/python3.11/dist-packages, on
# Debian's sys.path), else lib/pythonX.Y/site-packages under the prefix.
if(NOT LTLMP_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python_EXECUTABLE} -c
      "import sysconfig,sys; print(sysconfig.get_path('platlib'))"
    OUTPUT_VARIABLE _ltlmp_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
  cmake_path(IS_PREFIX CMAKE_INSTALL_PREFIX "${_ltlmp_platlib}" NORMALIZE _ltlmp_under_prefix)
  if(_ltlmp_under_prefix)
    file(RELATIVE_PATH _ltlmp_rel "${CMAKE_INSTALL_PREFIX}" "${_ltlmp_platlib}")
  else()
    set(_ltlmp_rel lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages)
  endif()
  set(LTLMP_PYTHON_INSTALL_DIR ${_ltlmp_rel} CACHE STRING "Install folder of the Python package, relative to the prefix")
endif()
install(TARGETS ltlmp_python LIBRARY DESTINATION ${LTLMP_PYTHON_INSTALL_DIR}/ltlmp COMPONENT python)
foreach(f IN LISTS LTLMP_PYTHON_FILES)
  install(FILES ltlmp/${f} DESTINATION ${LTLMP_PYTHON_INSTALL_DIR}/ltlmp COMPONENT python)
endforeach()

if(LTLMP_BUILD_TESTS AND TARGET ltlmp)
  # pytest on the build tree's package (python/tests; docs/python.md).
  add_test(NAME python_module
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_module PROPERTIES
    LABELS "python"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;LTLMP_SOURCE_DIR=${PROJECT_SOURCE_DIR};LTLMP_CLI=$<TARGET_FILE:ltlmp>"
    TIMEOUT 900)
endif()

if(LTLMP_BUILD_TESTS)
  # `cmake --install --component python` into a scratch prefix, then import
  # from there in a fresh interpreter: the installed layout works on its own.
  add_test(NAME python_install
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install-test
                   -DREL=${LTLMP_PYTHON_INSTALL_DIR} -DPYTHON=${Python_EXECUTABLE}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_install.cmake)
  set_tests_properties(python_install PROPERTIES LABELS "python;install" TIMEOUT 300)
endif()
