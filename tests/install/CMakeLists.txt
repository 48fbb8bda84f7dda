# Installs this build into a scratch prefix, then builds and runs a tiny
# project that only does find_package(ltlmp) and links ltlmp::automaton: the
# way people embed one module.
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
          -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DCONSUMER_SRC=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-work
          -DGENERATOR=${CMAKE_GENERATOR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS "install" TIMEOUT 600)

# The programs of docs/examples (docs/extending.md), built against the
# installed package and run on the bundled case studies.
add_test(NAME install_examples
  COMMAND ${CMAKE_COMMAND}
          -DBUILD_DIR=${PROJECT_BINARY_DIR}
          -DEXAMPLES_SRC=${PROJECT_SOURCE_DIR}/docs/examples
          -DDATA_DIR=${PROJECT_SOURCE_DIR}/data
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/examples-work
          -DGENERATOR=${CMAKE_GENERATOR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_examples.cmake)
set_tests_properties(install_examples PROPERTIES LABELS "install" TIMEOUT 900)
