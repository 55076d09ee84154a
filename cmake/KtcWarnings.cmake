# ktc_set_warnings(target): warnings as PRIVATE options, never global flags. KTC_WERROR (on by
# default, as in CI) makes them errors, so that a fresh Release or sanitizer build stays at zero
# warnings; -DKTC_WERROR=OFF for a compiler that warns where ours does not.
option(KTC_WERROR "compiler warnings of ktc's own targets are errors" ON)
function(ktc_set_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                             -Wno-sign-conversion -Wnon-virtual-dtor -Wold-style-cast)
    if(KTC_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  elseif(MSVC)
    target_compile_options(${target} PRIVATE /W4)
  endif()
endfunction()
