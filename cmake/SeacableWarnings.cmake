# SPDX-License-Identifier: MIT
# Warning and sanitizer flags, applied to seacable's own targets only (never to the dependencies).
function(seacable_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                           $<$<BOOL:${SEACABLE_WERROR}>:-Werror>)
  # No a * b + c fused into one FMA behind our backs: GCC contracts by default in C++, and only the
  # AVX2/AVX-512 builds of the wave kernels could, so results would differ from machine to machine.
  target_compile_options(${target} PRIVATE -ffp-contract=off)
  # GCC 12 reports false -Wrestrict overlaps inside std::string concatenation at -O2/-O3
  # (https://gcc.gnu.org/bugzilla/show_bug.cgi?id=105651); the warning stays on for other compilers.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(SEACABLE_SANITIZE)
    # UndefinedBehaviorSanitizer without the checks AddressSanitizer already makes, which cost a quarter of
    # the sanitized build's compile time (GCC 12, the library's heaviest batch: 53 s of CPU instead of 70):
    # null (ASan reports the fault of a null access with its stack), object-size (ASan's redzones catch the
    # same out-of-object accesses), pointer-overflow (ASan catches the access a wrapped pointer makes),
    # alignment (x86-64 tolerates misaligned scalars; a misaligned SIMD load faults, and ASan reports the
    # fault) and vptr (a member call on an object of another dynamic type: seacable never downcasts; on a
    # dead object it is ASan's use-after-free). Kept: signed overflow, shifts, division by zero, bounds
    # of arrays, bool and enum loads, missing returns.
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize=null,object-size,pointer-overflow,alignment,vptr
                                             -fno-sanitize-recover=all)
    # The sanitizers' instrumentation makes GCC's flow analysis report uninitialised uses inside libstdc++
    # (std::regex, std::function) that are not there; the Release build keeps the warning.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
