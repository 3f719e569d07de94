# Importer and exporter plugins, against the interfaces in core/plugin.
add_library(mien_plugin_waters STATIC waters/WatersFace.cpp)
add_library(mien::plugin_waters ALIAS mien_plugin_waters)
target_include_directories(mien_plugin_waters PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mien_plugin_waters PUBLIC mien::model)
set_target_properties(mien_plugin_waters PROPERTIES POSITION_INDEPENDENT_CODE ON)
mien_set_warnings(mien_plugin_waters)

# Mesh importers: PLY, OFF and STL through our own readers (every face the file has, whatever
# its topology), everything else through Assimp; the PLY exporter (our own writer).
find_package(assimp REQUIRED)
add_library(mien_plugin_meshes STATIC
  meshes/AssimpImporter.cpp
  meshes/AssimpLog.cpp
  meshes/AssimpProbe.cpp
  meshes/AssimpScene.cpp
  meshes/OffReader.cpp
  meshes/PolygonMeshImporters.cpp
  meshes/PlyBody.cpp
  meshes/PlyExporter.cpp
  meshes/PlyHeader.cpp
  meshes/PlyReader.cpp
  meshes/StlReader.cpp)
add_library(mien::plugin_meshes ALIAS mien_plugin_meshes)
target_include_directories(mien_plugin_meshes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mien_plugin_meshes PUBLIC mien::plugin PRIVATE assimp::assimp)
mien_set_warnings(mien_plugin_meshes)

# glTF/GLB out through tinygltf: expressions as morph targets, clips as weight animations.
add_library(mien_plugin_gltf STATIC gltf/GltfBuilder.cpp gltf/GltfExporter.cpp gltf/MorphPlan.cpp)
add_library(mien::plugin_gltf ALIAS mien_plugin_gltf)
target_include_directories(mien_plugin_gltf PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mien_plugin_gltf PUBLIC mien::plugin PRIVATE TinyGLTF::TinyGLTF)
mien_set_warnings(mien_plugin_gltf)

# Clip importers: takes from performance capture (Live Link Face, OpenFace) and lip sync (Rhubarb);
# a clip out as a Live Link Face CSV or an action-unit CSV.
add_library(mien_plugin_clips STATIC
  clips/AuCsvExporter.cpp
  clips/CsvReader.cpp
  clips/LipSync.cpp
  clips/LipSyncImporters.cpp
  clips/LiveLinkExporter.cpp
  clips/LiveLinkImporter.cpp
  clips/OpenFaceImporter.cpp
  clips/PapagayoImporter.cpp
  clips/PyFeatImporter.cpp)
add_library(mien::plugin_clips ALIAS mien_plugin_clips)
target_include_directories(mien_plugin_clips PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mien_plugin_clips PUBLIC mien::plugin)
mien_set_warnings(mien_plugin_clips)

# The built-in plugins, linked statically into the program.
add_library(mien_plugins_builtin STATIC builtins/Builtins.cpp)
add_library(mien::plugins_builtin ALIAS mien_plugins_builtin)
target_include_directories(mien_plugins_builtin PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mien_plugins_builtin PUBLIC mien::plugin mien::plugin_waters mien::plugin_meshes mien::plugin_gltf
  mien::plugin_clips)
mien_set_warnings(mien_plugins_builtin)

# Waters' reader also as a module loaded at run time (the tests load it from the build tree).
add_library(mien_waters_module MODULE waters/WatersPlugin.cpp waters/WatersFace.cpp)
target_include_directories(mien_waters_module PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mien_waters_module PRIVATE mien::plugin)
set_target_properties(mien_waters_module PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden)
mien_set_warnings(mien_waters_module)
