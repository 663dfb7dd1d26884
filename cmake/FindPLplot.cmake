# Finds PLplot's C library and gives the target PLPLOT::plplot.
# Debian 12's own plplotConfig.cmake cannot be used: it imports targets of
# every binding (Tcl, Qt, Octave, ...) and fails when their optional packages
# are not installed, so this module locates the C library directly.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(PC_PLPLOT QUIET plplot)
endif()
find_path(PLplot_INCLUDE_DIR plplot/plplot.h HINTS ${PC_PLPLOT_INCLUDEDIR})
find_library(PLplot_LIBRARY NAMES plplot HINTS ${PC_PLPLOT_LIBDIR})
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(PLplot REQUIRED_VARS PLplot_LIBRARY PLplot_INCLUDE_DIR)
if(PLplot_FOUND AND NOT TARGET PLPLOT::plplot)
  add_library(PLPLOT::plplot UNKNOWN IMPORTED)
  set_target_properties(PLPLOT::plplot PROPERTIES
      IMPORTED_LOCATION "${PLplot_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${PLplot_INCLUDE_DIR};${PLplot_INCLUDE_DIR}/plplot")
endif()
