# Strict warnings for the project's own targets only (never global flags).
function(snarc_set_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wshadow
                                             -Wdouble-promotion -Wold-style-cast)
  endif()
endfunction()
