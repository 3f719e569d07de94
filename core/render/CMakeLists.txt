# mien::render — the VTK scene of a face (skin, eyes, muscle/normal/tag glyphs, display modes,
# camera presets) and offscreen rendering. VTK, no Qt. Depends on mien::model.
add_library(mien_render STATIC
  BatchRender.cpp
  Camera.cpp
  DatasetManifest.cpp
  DatasetRender.cpp
  DisplaySettings.cpp
  FaceScene.cpp
  Lighting.cpp
  MuscleHighlight.cpp
  NormalSample.cpp
  OffscreenRenderer.cpp
  PngQueue.cpp
  PngWriter.cpp
  PoseMapper.cpp
  SceneDisplay.cpp
  SceneGlyphs.cpp
  ScenePicking.cpp
  SkinSurface.cpp
  VtkMessages.cpp
)
add_library(mien::render ALIAS mien_render)
target_include_directories(mien_render PUBLIC ${PROJECT_SOURCE_DIR}/core)
# libpng and libjpeg decode PNG and JPEG textures (SkinSurface.cpp: VTK 9.1's PNG reader crashes
# on bad files, its JPEG memory reader reads past a cut-short buffer); libdeflate compresses
# rendered frames (PngWriter.cpp: several times faster than vtkPNGWriter).
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
target_link_libraries(mien_render PUBLIC mien::model ${VTK_LIBRARIES} PRIVATE PNG::PNG JPEG::JPEG PkgConfig::LIBDEFLATE)
vtk_module_autoinit(TARGETS mien_render MODULES ${VTK_LIBRARIES})
mien_set_warnings(mien_render)
