# libFuzzer targets, one per reader (MIEN_BUILD_FUZZERS, preset "fuzz"; run them with
# scripts/fuzz). The libraries they link are built with -fsanitize=fuzzer-no-link,address,undefined
# by the top-level CMakeLists.txt; the targets add libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MIEN_BUILD_FUZZERS needs clang (libFuzzer): use the \"fuzz\" preset")
endif()

add_custom_target(mien_fuzzers)
# mien_fuzz_NAME from SOURCE, linking the libraries that follow.
function(mien_add_fuzzer_from name source)
  add_executable(mien_fuzz_${name} ${source})
  target_link_libraries(mien_fuzz_${name} PRIVATE ${ARGN})
  target_compile_options(mien_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(mien_fuzz_${name} PRIVATE -fsanitize=fuzzer)
  mien_set_warnings(mien_fuzz_${name})
  add_dependencies(mien_fuzzers mien_fuzz_${name})
endfunction()
function(mien_add_fuzzer name)
  mien_add_fuzzer_from(${name} ${name}.cpp ${ARGN})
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

mien_add_fuzzer(vocabulary mien::model)

# The take readers: take.cpp once per clip importer, its factory and input extension given.
function(mien_add_take_fuzzer name factory extension)
  mien_add_fuzzer_from(${name} take.cpp mien::plugin_clips)
  target_compile_definitions(mien_fuzz_${name} PRIVATE MIEN_TAKE_IMPORTER=${factory}
                                                       MIEN_TAKE_EXTENSION="${extension}")
endfunction()
mien_add_take_fuzzer(openface makeOpenFaceImporter .csv)
mien_add_take_fuzzer(pyfeat makePyFeatImporter .csv)
mien_add_take_fuzzer(livelink makeLiveLinkImporter .csv)
mien_add_take_fuzzer(rhubarb_tsv makeRhubarbTsvImporter .tsv)
mien_add_take_fuzzer(rhubarb_json makeRhubarbJsonImporter .json)
mien_add_take_fuzzer(rhubarb_xml makeRhubarbXmlImporter .xml)
mien_add_take_fuzzer(moho makeMohoSwitchImporter .dat)
mien_add_take_fuzzer(papagayo makePapagayoImporter .pgo)

add_executable(mien_fuzz_seeds seeds.cpp)
target_link_libraries(mien_fuzz_seeds PRIVATE mien::model)
mien_set_warnings(mien_fuzz_seeds)
add_dependencies(mien_fuzzers mien_fuzz_seeds)
