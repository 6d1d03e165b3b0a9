# Run at every build (the uavvlc_git_info target): writes OUT with the source tree's git
# commit and whether tracked files differ from it. configure_file rewrites OUT only when
# its text changes, so a build with nothing new recompiles nothing. Without git or a
# repository (a source tarball) both facts are "unknown".
# Inputs: -DSRC=<source dir> -DOUT=<header> -DIN=<template> -DGIT=<git executable or empty>
set(UAVVLC_GIT_COMMIT unknown)
set(UAVVLC_GIT_DIRTY "\"unknown\"")
if(GIT)
  execute_process(COMMAND ${GIT} -C ${SRC} rev-parse --verify HEAD
                  OUTPUT_VARIABLE _commit RESULT_VARIABLE _rc ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(_rc EQUAL 0 AND _commit MATCHES "^[0-9a-f]+$")
    set(UAVVLC_GIT_COMMIT ${_commit})
    # --no-optional-locks: a read-only look, it never takes the index lock.
    execute_process(COMMAND ${GIT} --no-optional-locks -C ${SRC} status --porcelain --untracked-files=no
                    OUTPUT_VARIABLE _status RESULT_VARIABLE _rc ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(_rc EQUAL 0 AND _status STREQUAL "")
      set(UAVVLC_GIT_DIRTY false)
    elseif(_rc EQUAL 0)
      set(UAVVLC_GIT_DIRTY true)
    endif()
  endif()
endif()
configure_file(${IN} ${OUT} @ONLY)
