# ctest git_info_without_repository: cmake/git_info.cmake outside any git repository (a source
# tarball) writes "unknown" for both facts, with git present and without it.
# Inputs: -DSCRIPT=<git_info.cmake> -DIN=<template> -DWORK=<scratch dir> -DGIT=<git or empty>
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/src)
foreach(git "${GIT}" "")
  execute_process(COMMAND ${CMAKE_COMMAND} -DSRC=${WORK}/src -DGIT=${git} -DIN=${IN} -DOUT=${WORK}/out.hpp
                          -P ${SCRIPT} RESULT_VARIABLE rc)
  file(READ ${WORK}/out.hpp text)
  if(NOT rc EQUAL 0 OR NOT text MATCHES "git_commit = \"unknown\"" OR NOT text MATCHES "R\"\\(\"unknown\"\\)\"")
    message(FATAL_ERROR "git_info.cmake (git '${git}') without a repository wrote:\n${text}")
  endif()
endforeach()
file(REMOVE_RECURSE ${WORK})
