# cmake -DFASTDDSGEN=… -DIDL=… -DROOT=… -DOUT=… -DSCRATCH=… -P run_fastddsgen.cmake
get_filename_component(name ${IDL} NAME_WE)
file(REMOVE_RECURSE ${SCRATCH})
# -t: its preprocessed copies (<name>.idl.cc) go to the scratch folder, not the system's /tmp.
file(MAKE_DIRECTORY ${SCRATCH}/tmp ${OUT})
execute_process(COMMAND ${FASTDDSGEN} -typeros2 -cs -replace -I ${ROOT} -d ${SCRATCH} -t ${SCRATCH}/tmp
                        ${IDL}
                RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT rc EQUAL 0 OR NOT EXISTS ${SCRATCH}/${name}.h)
  message(FATAL_ERROR "fastddsgen failed on ${IDL}:\n${log}")
endif()
foreach(f ${name}.h ${name}.cxx ${name}PubSubTypes.h ${name}PubSubTypes.cxx)
  file(COPY_FILE ${SCRATCH}/${f} ${OUT}/${f} ONLY_IF_DIFFERENT)
endforeach()
