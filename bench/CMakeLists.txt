# Benchmarks and figure-printing programs, one folder per part of the system.
foreach(part parser perception grounding dialog learning serve bridge)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
