find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per folder of tests/, labelled by what it checks.
file(GLOB SHAKEBOX_TEST_DIRS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${SHAKEBOX_TEST_DIRS})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
    file(GLOB_RECURSE dir_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
    if(dir_sources)
      set(target ${dir}_tests)
      add_executable(${target} ${dir_sources})
      target_link_libraries(${target} PRIVATE shakebox_lib GTest::gtest GTest::gtest_main)
      target_compile_definitions(${target} PRIVATE
        SHAKEBOX_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
        SHAKEBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        SHAKEBOX_BINARY="$<TARGET_FILE:shakebox>")
      add_dependencies(${target} shakebox)
      if(dir STREQUAL "physics")
        set(label physics)
      elseif(dir STREQUAL "app")
        set(label regression)
      else()
        set(label unit)
      endif()
      gtest_discover_tests(${target} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
    endif()
  endif()
endforeach()
