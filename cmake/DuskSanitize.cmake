# DUSK_SANITIZE=ON: AddressSanitizer and UndefinedBehaviorSanitizer on every target (compile and
# link), UB reports fatal; for `scripts/test.sh --sanitize`, which builds in its own folder.
# Run with ASAN_OPTIONS/UBSAN_OPTIONS/LSAN_OPTIONS as scripts/test.sh sets them (the leak
# suppressions are tests/sanitize/lsan.supp).
option(DUSK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(DUSK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# DUSK_FUZZ=ON: the libFuzzer targets of tests/fuzz (clang only; scripts/fuzz.sh), with every
# target instrumented for coverage and built with AddressSanitizer and UBSan.
option(DUSK_FUZZ "Build the libFuzzer targets (clang)" OFF)
if(DUSK_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "DUSK_FUZZ needs clang (libFuzzer): configure with CXX=clang++ CC=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
