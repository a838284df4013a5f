# magfloor_idl_library(<target> IDLS a.idl b.idl ...)
# Runs fastddsgen (with -typeobject, so a spy can print samples by discovered type) at build time and
# compiles what it writes into a static library. Generated code is never checked in.
find_program(FASTDDSGEN fastddsgen REQUIRED)
# One fastddsgen at a time: two running side by side (ninja -j) were seen to read an included IDL file as empty
# ("common.idl:1:0: mismatched input '<EOF>'"), the preprocessor's temporary files colliding.
set_property(GLOBAL APPEND PROPERTY JOB_POOLS fastddsgen=1)

function(magfloor_idl_library target)
  cmake_parse_arguments(ARG "" "" "IDLS" ${ARGN})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
  file(MAKE_DIRECTORY ${out_dir})
  set(sources "")
  set(abs_idls "")
  foreach(idl ${ARG_IDLS})
    get_filename_component(abs ${idl} ABSOLUTE)
    list(APPEND abs_idls ${abs})
  endforeach()
  foreach(abs ${abs_idls})
    get_filename_component(stem ${abs} NAME_WE)
    set(outs
      ${out_dir}/${stem}.cxx ${out_dir}/${stem}.h
      ${out_dir}/${stem}PubSubTypes.cxx ${out_dir}/${stem}PubSubTypes.h
      ${out_dir}/${stem}TypeObject.cxx ${out_dir}/${stem}TypeObject.h)
    add_custom_command(
      OUTPUT ${outs}
      COMMAND ${FASTDDSGEN} -cs -typeobject -replace -I ${CMAKE_CURRENT_SOURCE_DIR} -d ${out_dir} ${abs}
      DEPENDS ${abs_idls}
      COMMENT "fastddsgen ${stem}.idl"
      JOB_POOL fastddsgen
      VERBATIM)
    list(APPEND sources ${out_dir}/${stem}.cxx ${out_dir}/${stem}PubSubTypes.cxx ${out_dir}/${stem}TypeObject.cxx)
  endforeach()
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} SYSTEM PUBLIC ${out_dir})
  target_link_libraries(${target} PUBLIC fastrtps fastcdr)
  # Generated code: keep our warning flags off it.
  target_compile_options(${target} PRIVATE -w)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
