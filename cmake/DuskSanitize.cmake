# DUSK_SANITIZE=ON: AddressSanitizer and UndefinedBehaviorSanitizer on every target (compile and
# link), UB reports fatal; for `scripts/test.sh --sanitize`, which builds in its own folder.
# Run with ASAN_OPTIONS/UBSAN_OPTIONS/LSAN_OPTIONS as scripts/test.sh sets them (the leak
# suppressions are tests/sanitize/lsan.supp).
option(DUSK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(DUSK_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
