# CANDELA_SANITIZE: a comma-separated list of sanitizers to build everything
# with, passed to -fsanitize= (GCC or Clang). Supported: "address,undefined"
# and "thread" (ThreadSanitizer cannot be combined with AddressSanitizer).
#   cmake -S . -B build-asan -DCANDELA_SANITIZE=address,undefined
#   cmake -S . -B build-tsan -DCANDELA_SANITIZE=thread
# Undefined behaviour is made fatal (-fno-sanitize-recover) so that a test
# that triggers it fails instead of printing a warning nobody reads.
# scripts/sanitize builds and runs the suite this way.
set(CANDELA_SANITIZE "" CACHE STRING "Sanitizers to build with: address,undefined or thread (empty: none)")

if(CANDELA_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "CANDELA_SANITIZE needs GCC or Clang, not ${CMAKE_CXX_COMPILER_ID}")
  endif()
  string(REPLACE "," ";" _candela_sanitizers "${CANDELA_SANITIZE}")
  foreach(s IN LISTS _candela_sanitizers)
    if(NOT s MATCHES "^(address|undefined|thread|leak)$")
      message(FATAL_ERROR "CANDELA_SANITIZE: unknown sanitizer '${s}' (expected address, undefined, leak or thread)")
    endif()
  endforeach()
  if("thread" IN_LIST _candela_sanitizers AND "address" IN_LIST _candela_sanitizers)
    message(FATAL_ERROR "CANDELA_SANITIZE: thread cannot be combined with address")
  endif()
  # -g1: line tables only, enough for file:line in every report, and much faster to compile than -g.
  set(_candela_sanitize_flags -fsanitize=${CANDELA_SANITIZE} -fno-omit-frame-pointer -g1)
  if("undefined" IN_LIST _candela_sanitizers)
    list(APPEND _candela_sanitize_flags -fno-sanitize-recover=undefined)
  endif()
  # Applied to every target of the project (libraries, tests, the CLI, fuzz
  # targets); system libraries (Embree, TBB, OpenEXR, OCIO) stay uninstrumented.
  add_compile_options(${_candela_sanitize_flags})
  add_link_options(-fsanitize=${CANDELA_SANITIZE})
  message(STATUS "Candela: building with -fsanitize=${CANDELA_SANITIZE}")
endif()
