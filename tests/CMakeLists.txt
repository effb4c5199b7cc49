include(GoogleTest)

# breakwater_add_test(NAME SOURCES... LIBS... [LABELS ...]): one GoogleTest executable,
# its tests discovered into ctest.
function(breakwater_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main breakwater_options)
  target_compile_definitions(${name} PRIVATE
    BREAKWATER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    BREAKWATER_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # One label per executable (a module such as io or solver; unit otherwise):
  # gtest_discover_tests cannot pass a list through PROPERTIES.
  set(label unit)
  if(ARG_LABELS)
    list(GET ARG_LABELS 0 label)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(unit)
add_subdirectory(mpi)
add_subdirectory(mpi_solver)
add_subdirectory(integration)
add_subdirectory(validation)
add_subdirectory(stress)

# The C++ sources stay formatted as .clang-format says (scripts/install_deps.sh installs
# clang-format; without it the test fails rather than passing unchecked).
add_test(NAME format_check COMMAND ${PROJECT_SOURCE_DIR}/scripts/check_format.sh)
set_tests_properties(format_check PROPERTIES LABELS "format" TIMEOUT 300)
