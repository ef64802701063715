find_package(GTest REQUIRED)
include(GoogleTest)
set(OMMGPS_TESTS_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# ommgps_test(<name> SOURCES <files...> LIBS <targets...>)
# Tests find the real data sets through OMMGPS_SHARED_DATA (or the environment variable of
# that name) and skip, with a message, where they are absent.
function(ommgps_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main ommgps_warnings)
  target_include_directories(${name} PRIVATE ${OMMGPS_TESTS_DIR})
  target_compile_definitions(${name} PRIVATE
    OMMGPS_SHARED_DATA="${OMMGPS_SHARED_DATA}"
    OMMGPS_TEST_DATA="${OMMGPS_TESTS_DIR}/data"
    OMMGPS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    OMMGPS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB test_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(dir ${test_dirs})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
