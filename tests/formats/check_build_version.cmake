# The build version without git history (a source tarball) is the project
# version; with it, the project version and the commit. Run with -P:
#   -DSCRIPT=cmake/BuildVersion.cmake -DSOURCE_DIR=<the checkout> -DWORK=<scratch>
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/tarball)
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${WORK}/tarball -DVERSION=9.8.7
                        -DOUT=${WORK}/tarball.cpp -P ${SCRIPT} RESULT_VARIABLE rc)
file(READ ${WORK}/tarball.cpp text)
if(NOT rc EQUAL 0 OR NOT text MATCHES "return \"9\\.8\\.7\";")
  message(FATAL_ERROR "a tree without git must give the project version, got:\n${text}")
endif()
if(EXISTS ${SOURCE_DIR}/.git)
  execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${SOURCE_DIR} -DVERSION=9.8.7
                          -DOUT=${WORK}/git.cpp -P ${SCRIPT} RESULT_VARIABLE rc)
  file(READ ${WORK}/git.cpp text)
  # A tag has a dot (v1.2); a bare commit hash, even one starting with a
  # digit, must come after the project version.
  if(NOT rc EQUAL 0 OR NOT text MATCHES "return \"(9\\.8\\.7\\+g[0-9a-f]+|v?[0-9]+\\.[0-9]+[^\"]*)(-dirty)?\";")
    message(FATAL_ERROR "a git checkout must give VERSION+gCOMMIT or its tag, got:\n${text}")
  endif()
  # Unchanged text: the file is not rewritten (nothing recompiles).
  file(TIMESTAMP ${WORK}/git.cpp before "%s")
  execute_process(COMMAND ${CMAKE_COMMAND} -E sleep 1.1)
  execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${SOURCE_DIR} -DVERSION=9.8.7
                          -DOUT=${WORK}/git.cpp -P ${SCRIPT})
  file(TIMESTAMP ${WORK}/git.cpp after "%s")
  if(NOT before STREQUAL after)
    message(FATAL_ERROR "the version file was rewritten with the same text")
  endif()
endif()
