# dusk_module(<name> SOURCES <.cpp ...> [PUBLIC <targets ...>] [PRIVATE <targets ...>])
#
# Declares a module: the static library dusk_<name> from its folder's sources, with the folder's
# include/ as its only include root (its headers are "dusk/<name>/<file>.h", in namespace
# dusk::<name>; the foundation's are "dusk/<file>.h", in dusk). A module sees the headers of the
# modules it links and nothing else, so the build itself rejects an include that goes against the
# dependency direction: PUBLIC for what its headers include, PRIVATE for what only its sources do.
function(dusk_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(dusk_${name} STATIC ${ARG_SOURCES})
  target_include_directories(dusk_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(dusk_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE} dusk_warnings)
endfunction()
