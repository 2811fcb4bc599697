# One gtest binary per library, mirroring the source tree. A folder joins when it
# has a CMakeLists.txt. Labels: unit, db, e2e, browser.
set(GDA_TEST_DATA_DIR ${PROJECT_SOURCE_DIR}/data)
set(GDA_TEST_FIXTURES_DIR ${PROJECT_SOURCE_DIR}/tests/fixtures)
foreach(part agent/util agent/semantics agent/parser agent/world agent/grounding agent/perception
             agent/dialog agent/learning agent/sim server/store server/http server/hit server/cli browser)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
