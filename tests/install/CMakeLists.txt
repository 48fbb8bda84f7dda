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
