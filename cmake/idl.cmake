# gpmppi_generate_idl(TARGET <name> ROOT <idl root> PACKAGES <pkg>...)
# Runs fastddsgen (ROS 2 type names, no type objects) on every <root>/<pkg>/msg/*.idl and builds the
# generated sources into a static library. fastddsgen also writes the files of every included IDL
# next to its output (and fails on several files in one call), so each IDL is generated into its own
# scratch folder and only its own four files are copied out (cmake/run_fastddsgen.cmake).
find_program(FASTDDSGEN fastddsgen REQUIRED)

function(gpmppi_generate_idl)
  cmake_parse_arguments(ARG "" "TARGET;ROOT" "PACKAGES" ${ARGN})
  set(gen_root ${CMAKE_CURRENT_BINARY_DIR}/generated)
  set(sources "")
  foreach(pkg ${ARG_PACKAGES})
    file(GLOB idl_files CONFIGURE_DEPENDS ${ARG_ROOT}/${pkg}/msg/*.idl)
    foreach(idl ${idl_files})
      get_filename_component(name ${idl} NAME_WE)
      set(out ${gen_root}/${pkg}/msg)
      set(outputs ${out}/${name}.cxx ${out}/${name}PubSubTypes.cxx ${out}/${name}.h
                  ${out}/${name}PubSubTypes.h)
      add_custom_command(
        OUTPUT ${outputs}
        COMMAND ${CMAKE_COMMAND} -DFASTDDSGEN=${FASTDDSGEN} -DIDL=${idl} -DROOT=${ARG_ROOT}
                -DOUT=${out} -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/scratch/${pkg}/${name}
                -P ${PROJECT_SOURCE_DIR}/cmake/run_fastddsgen.cmake
        DEPENDS ${idl} ${PROJECT_SOURCE_DIR}/cmake/run_fastddsgen.cmake
        COMMENT "fastddsgen ${pkg}/msg/${name}.idl"
        VERBATIM)
      list(APPEND sources ${outputs})
    endforeach()
  endforeach()
  add_library(${ARG_TARGET} STATIC ${sources})
  target_include_directories(${ARG_TARGET} SYSTEM PUBLIC ${gen_root})
  target_link_libraries(${ARG_TARGET} PUBLIC fastcdr fastrtps)
  target_compile_options(${ARG_TARGET} PRIVATE -w ${GPMPPI_ARCH_FLAGS})
endfunction()
