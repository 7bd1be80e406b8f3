# csef_target_warnings(target): the project's warning set, applied to our own targets only
# (third-party headers are included as SYSTEM so they do not trip it).
function(csef_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(CSEF_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
