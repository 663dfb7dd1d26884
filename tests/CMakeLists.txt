lblcheck_add_test_pch()
# Tests mirror the library folders. A folder joins once it has a CMakeLists.txt.
foreach(dir IN ITEMS architecture core scenarios acoustics oracle reports replies estimators transport
                    conformance sweep fuzz sim logs demo cli reliability scale diff formats)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
