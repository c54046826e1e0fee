# Finds the three OpenCV 4 modules the port layer uses (core, imgcodecs,
# imgproc) without OpenCV's full CMake package, which Debian ships only with
# every module (libopencv-dev). Defines ArtsegOpenCV::core, ::imgcodecs, ::imgproc.
find_path(ArtsegOpenCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4)
set(_artseg_cv_vars ArtsegOpenCV_INCLUDE_DIR)
foreach(_module core imgcodecs imgproc)
  find_library(ArtsegOpenCV_${_module}_LIBRARY NAMES opencv_${_module})
  list(APPEND _artseg_cv_vars ArtsegOpenCV_${_module}_LIBRARY)
endforeach()
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(ArtsegOpenCV REQUIRED_VARS ${_artseg_cv_vars})
if(ArtsegOpenCV_FOUND)
  foreach(_module core imgcodecs imgproc)
    if(NOT TARGET ArtsegOpenCV::${_module})
      add_library(ArtsegOpenCV::${_module} UNKNOWN IMPORTED)
      set_target_properties(ArtsegOpenCV::${_module} PROPERTIES
        IMPORTED_LOCATION "${ArtsegOpenCV_${_module}_LIBRARY}"
        INTERFACE_INCLUDE_DIRECTORIES "${ArtsegOpenCV_INCLUDE_DIR}")
    endif()
  endforeach()
  set_property(TARGET ArtsegOpenCV::imgcodecs APPEND PROPERTY INTERFACE_LINK_LIBRARIES ArtsegOpenCV::core)
  set_property(TARGET ArtsegOpenCV::imgproc APPEND PROPERTY INTERFACE_LINK_LIBRARIES ArtsegOpenCV::core)
endif()
