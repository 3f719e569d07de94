# Importer and exporter plugins. The plugin interfaces (issue 7) are to come; for now the
# readers here are plain libraries the application calls through its document loader.
add_library(mien_plugin_waters STATIC waters/WatersFace.cpp)
add_library(mien::plugin_waters ALIAS mien_plugin_waters)
target_include_directories(mien_plugin_waters PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/waters)
target_link_libraries(mien_plugin_waters PUBLIC mien::model)
mien_set_warnings(mien_plugin_waters)
