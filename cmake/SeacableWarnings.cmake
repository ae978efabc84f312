# SPDX-License-Identifier: MIT
# Warning and sanitizer flags, applied to seacable's own targets only (never to the dependencies).
function(seacable_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           $<$<BOOL:${SEACABLE_WERROR}>:-Werror>)
  if(SEACABLE_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
