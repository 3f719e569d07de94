# libFuzzer targets, one per reader (MIEN_BUILD_FUZZERS, preset "fuzz"; run them with
# scripts/fuzz). The libraries they link are built with -fsanitize=fuzzer-no-link,address,undefined
# by the top-level CMakeLists.txt; the targets add libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MIEN_BUILD_FUZZERS needs clang (libFuzzer): use the \"fuzz\" preset")
endif()

add_custom_target(mien_fuzzers)
function(mien_add_fuzzer name)
  add_executable(mien_fuzz_${name} ${name}.cpp)
  target_link_libraries(mien_fuzz_${name} PRIVATE ${ARGN})
  target_compile_options(mien_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(mien_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  mien_set_warnings(mien_fuzz_${name})
  add_dependencies(mien_fuzzers mien_fuzz_${name})
endfunction()

mien_add_fuzzer(project mien::model)
mien_add_fuzzer(library mien::model)
mien_add_fuzzer(obj mien::model)
mien_add_fuzzer(curve mien::model)
mien_add_fuzzer(waters_faceline mien::plugin_waters)
mien_add_fuzzer(waters_index mien::plugin_waters)
mien_add_fuzzer(waters_muscle mien::plugin_waters)
mien_add_fuzzer(mtl mien::model)
mien_add_fuzzer(ply mien::plugin_meshes)
mien_add_fuzzer(off mien::plugin_meshes)
mien_add_fuzzer(stl mien::plugin_meshes)
mien_add_fuzzer(assimp mien::plugin_meshes)

add_executable(mien_fuzz_seeds seeds.cpp)
target_link_libraries(mien_fuzz_seeds PRIVATE mien::model)
mien_set_warnings(mien_fuzz_seeds)
add_dependencies(mien_fuzzers mien_fuzz_seeds)
