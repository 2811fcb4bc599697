# Finds the OpenCV 4 modules gda uses (core, imgproc, imgcodecs, ml) from Debian's
# per-module -dev packages. Debian ships OpenCVConfig.cmake only in libopencv-dev,
# which pulls in every module (GUI, video, contrib); we want just these four.
# Defines the imported target OpenCVParts::OpenCVParts.
find_path(OpenCVParts_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
set(_gda_cv_libs "")
foreach(module core imgproc imgcodecs ml)
  find_library(OpenCVParts_${module}_LIBRARY opencv_${module})
  list(APPEND _gda_cv_libs ${OpenCVParts_${module}_LIBRARY})
  list(APPEND _gda_cv_vars OpenCVParts_${module}_LIBRARY)
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(OpenCVParts REQUIRED_VARS OpenCVParts_INCLUDE_DIR ${_gda_cv_vars})
if(OpenCVParts_FOUND AND NOT TARGET OpenCVParts::OpenCVParts)
  add_library(OpenCVParts::OpenCVParts INTERFACE IMPORTED)
  set_target_properties(OpenCVParts::OpenCVParts PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${OpenCVParts_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${_gda_cv_libs}")
endif()
