# BODYFIT_SANITIZE=ON (clang only): every target is built with AddressSanitizer (leaks included),
# UndefinedBehaviorSanitizer and float-cast-overflow (a double too large for the integer it is cast
# to, which gcc's -fsanitize=undefined does not check), each stopping the program at its first
# finding; and with libFuzzer's coverage instrumentation, so that the fuzz targets in tests/fuzz
# link against the same library as the unit tests. `./bodyfit.sh sanitize` builds and runs it.
if(NOT BODYFIT_SANITIZE)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "BODYFIT_SANITIZE needs clang (libFuzzer and float-cast-overflow): "
                      "configure with CC=clang-14 CXX=clang++-14")
endif()
set(BODYFIT_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
                            -fno-omit-frame-pointer)
add_compile_options(${BODYFIT_SANITIZER_FLAGS} -fsanitize=fuzzer-no-link)
add_link_options(${BODYFIT_SANITIZER_FLAGS})
# Optimised a little, so that the sanitised tests run in minutes, with line numbers in the reports
# and assertions kept.
set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O1 -g")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g")
