# csef_target_warnings(target): the project's warning set, applied to our own targets only
# (third-party headers are included as SYSTEM so they do not trip it).
function(csef_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  # GCC 12 reports -Wrestrict false positives inside libstdc++'s std::string operator+
  # (GCC bug 105329) at -O2; they point at char_traits.h, never at our code.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(CSEF_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
