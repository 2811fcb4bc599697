# Finds the OpenCV 4 modules gda uses (core, imgproc, imgcodecs, ml) from Debian's
# per-module -dev packages. Debian ships OpenCVConfig.cmake only in libopencv-dev,
# which pulls in every module (GUI, video, contrib); we want just these four.
# Defines the imported target OpenCVParts::OpenCVParts.
# imgcodecs is not linked but opened on its first imread/imencode
# (opencv_imgcodecs_on_demand.cc): linked, its ~120 dependencies cost every gda
# process ~0.1 s at start. Another imgcodecs function needs a line there.
find_path(OpenCVParts_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
set(_gda_cv_libs "")
foreach(module core imgproc imgcodecs ml)
  find_library(OpenCVParts_${module}_LIBRARY opencv_${module})
  if(NOT module STREQUAL "imgcodecs")
    list(APPEND _gda_cv_libs ${OpenCVParts_${module}_LIBRARY})
  endif()
  list(APPEND _gda_cv_vars OpenCVParts_${module}_LIBRARY)
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenCVParts REQUIRED_VARS OpenCVParts_INCLUDE_DIR ${_gda_cv_vars})
if(OpenCVParts_FOUND AND NOT TARGET OpenCVParts::OpenCVParts)
  # The soname (libopencv_imgcodecs.so.406), which the runtime package provides.
  set(_gda_imgcodecs_soname "")
  find_program(OpenCVParts_OBJDUMP NAMES objdump ${CMAKE_OBJDUMP})
  if(OpenCVParts_OBJDUMP)
    execute_process(COMMAND ${OpenCVParts_OBJDUMP} -p ${OpenCVParts_imgcodecs_LIBRARY}
                    OUTPUT_VARIABLE _gda_objdump ERROR_QUIET)
    string(REGEX MATCH "SONAME +([^ \n]+)" _gda_match "${_gda_objdump}")
    set(_gda_imgcodecs_soname "${CMAKE_MATCH_1}")
  endif()
  if(NOT _gda_imgcodecs_soname)
    get_filename_component(_gda_imgcodecs_soname ${OpenCVParts_imgcodecs_LIBRARY} REALPATH)
  endif()
  add_library(gda_opencv_imgcodecs_on_demand STATIC ${CMAKE_CURRENT_LIST_DIR}/opencv_imgcodecs_on_demand.cc)
  target_include_directories(gda_opencv_imgcodecs_on_demand PUBLIC ${OpenCVParts_INCLUDE_DIR})
  target_compile_definitions(gda_opencv_imgcodecs_on_demand PRIVATE GDA_IMGCODECS_SONAME="${_gda_imgcodecs_soname}")
  target_link_libraries(gda_opencv_imgcodecs_on_demand PUBLIC ${OpenCVParts_core_LIBRARY} ${CMAKE_DL_LIBS})
  add_library(OpenCVParts::OpenCVParts INTERFACE IMPORTED)
  set_target_properties(OpenCVParts::OpenCVParts PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OpenCVParts_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${_gda_cv_libs};gda_opencv_imgcodecs_on_demand")
endif()
