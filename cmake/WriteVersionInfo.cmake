# Run at build time by ShrVersion.cmake: -DGIT -DSOURCE -DVERSION -DTEMPLATE -DOUT.
set(SHR_COMMIT unknown)
if(GIT)
  execute_process(COMMAND ${GIT} -C ${SOURCE} describe --always --dirty
                  OUTPUT_VARIABLE commit RESULT_VARIABLE failed ERROR_QUIET
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT failed AND commit)
    set(SHR_COMMIT ${commit})
  endif()
endif()
set(SHR_VERSION ${VERSION})
# configure_file leaves the file untouched when its text is the same: nothing recompiles.
configure_file(${TEMPLATE} ${OUT} @ONLY)
