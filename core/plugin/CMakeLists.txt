# mien::plugin — the importer/exporter interfaces and the registry that loads plugins at run
# time (dlopen). Model types only: no Qt, no VTK.
add_library(mien_plugin STATIC Options.cpp Registry.cpp)
add_library(mien::plugin ALIAS mien_plugin)
target_include_directories(mien_plugin PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(mien_plugin PUBLIC mien::model ${CMAKE_DL_LIBS})
mien_set_warnings(mien_plugin)
