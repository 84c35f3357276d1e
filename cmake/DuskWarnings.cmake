# dusk_warnings: an INTERFACE target every dusk target links PRIVATE.
add_library(dusk_warnings INTERFACE)
target_compile_options(dusk_warnings INTERFACE
  -Wall -Wextra -Wshadow -Wimplicit-fallthrough -Wnon-virtual-dtor -Wpedantic
  $<$<BOOL:${DUSK_WERROR}>:-Werror>)
