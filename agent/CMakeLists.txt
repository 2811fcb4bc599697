# The agent core: one static library per folder, in dependency order.
# A folder joins the build when it has a CMakeLists.txt.
foreach(part util semantics parser world grounding perception dialog learning sim)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
