# The service side: store (SQLite), http (Beast), hit, bridge, and the gda command.
foreach(part store report http hit bridge cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
