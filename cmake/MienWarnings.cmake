# mien_set_warnings(target): the project's warning flags, applied to our own targets only
# (third-party headers come in as SYSTEM includes through their imported targets).
function(mien_set_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
                                             -Wnon-virtual-dtor -Wconversion-null)
  endif()
  # GCC 12 reports -Wrestrict falsely inside std::string's operator+ at -O2 (GCC bug 105329,
  # fixed in 13); it is noise from the standard library, not from our code.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
endfunction()
