# Every tests/test_*.c is one test program and one CTest test; the small
# assertion helpers live in check.h.  Tests run from the build folder with
# CRANKFILM_SOURCE_DIR pointing at the sources (examples, fixtures).
file(GLOB CRANKFILM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c)
foreach(src ${CRANKFILM_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${CRANKFILM_WARNINGS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE crankfilm)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "CRANKFILM_SOURCE_DIR=${PROJECT_SOURCE_DIR};CRANKFILM_BIN=$<TARGET_FILE:crankfilm_cli>"
    TIMEOUT 300)
endforeach()
# Shell tests drive the command-line program like a user would.
file(GLOB CRANKFILM_SHELL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli_*.sh)
foreach(script ${CRANKFILM_SHELL_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME ${name} COMMAND bash ${script})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "CRANKFILM_SOURCE_DIR=${PROJECT_SOURCE_DIR};CRANKFILM_BIN=$<TARGET_FILE:crankfilm_cli>"
    TIMEOUT 300)
endforeach()
