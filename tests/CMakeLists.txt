# Tests mirror the library folders. A folder joins once it has a CMakeLists.txt.
foreach(dir IN ITEMS core scenarios oracle acoustics reports estimators transport sweep fuzz sim cli
                    scale)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
