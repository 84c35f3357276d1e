# dusk_embed_files(TARGET <target> NAME <function> FILES <name>=<path> ...)
# Compiles the files into the target behind one function, `std::string_view dusk::<function>(key)`
# (the file's text by its <name>; declare it where it is used). Used for configs/island.yaml
# (embeddedConfig), the shaders (embeddedShader) and the OpenColorIO config (embeddedOcio).
function(dusk_embed_files)
  cmake_parse_arguments(ARG "" "TARGET;NAME" "FILES" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${ARG_NAME}.cpp)
  set(deps)
  set(pairs)
  foreach(pair IN LISTS ARG_FILES)
    string(REPLACE "=" ";" kv "${pair}")
    list(GET kv 0 key)
    list(GET kv 1 path)
    get_filename_component(path "${path}" ABSOLUTE)
    list(APPEND deps "${path}")
    list(APPEND pairs "${key}=${path}")
  endforeach()
  string(REPLACE ";" "|" pairs_arg "${pairs}")
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DNAME=${ARG_NAME} "-DPAIRS=${pairs_arg}"
            -P ${PROJECT_SOURCE_DIR}/cmake/DuskEmbedScript.cmake
    DEPENDS ${deps} ${PROJECT_SOURCE_DIR}/cmake/DuskEmbedScript.cmake
    COMMENT "Embedding ${ARG_NAME}" VERBATIM)
  target_sources(${ARG_TARGET} PRIVATE ${out})
endfunction()
