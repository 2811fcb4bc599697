# One gtest binary per library, mirroring the source tree. A folder joins when it
# has a CMakeLists.txt. Labels: unit, db, e2e, browser.
set(GDA_TEST_DATA_DIR ${PROJECT_SOURCE_DIR}/data)
set(GDA_TEST_FIXTURES_DIR ${PROJECT_SOURCE_DIR}/tests/fixtures)
# GDA_TEST_DIRS limits a build to some of them (e.g. "agent/dialog;agent/grounding").
set(GDA_TEST_DIRS "" CACHE STRING "test folders to build, separated by ';' (empty: all)")
foreach(part agent/util agent/semantics agent/parser agent/world agent/grounding agent/perception
             agent/dialog agent/learning agent/sim server/store server/report server/http server/hit server/bridge server/cli deploy browser)
  if(GDA_TEST_DIRS AND NOT part IN_LIST GDA_TEST_DIRS)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
