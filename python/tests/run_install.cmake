# python_install (python/CMakeLists.txt): installs the python component into
# PREFIX and imports it from PREFIX/REL with PYTHON, nothing else on the path.
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --component python --prefix ${PREFIX}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install --component python failed (${rc})")
endif()
set(check "import sys, ltlmp; p = ltlmp.__file__; assert p.startswith('${PREFIX}/'), p; \
d = ltlmp.translate('F a & F b'); assert d.num_states == 4; print('imported', p, ltlmp.__version__)")
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PREFIX}/${REL} ${PYTHON} -s -c "${check}"
                WORKING_DIRECTORY ${PREFIX} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed module does not import: ${err}")
endif()
