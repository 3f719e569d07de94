find_package(GTest REQUIRED)
include(GoogleTest)

# A stand-in face shared by the tests and the benchmark.
add_library(mien_testsupport STATIC support/SyntheticFace.cpp support/TestMeshes.h support/RunCommand.h
  support/MuscleChecks.h support/PoseChecks.h support/ProjectErrors.h)
add_library(mien::testsupport ALIAS mien_testsupport)
target_include_directories(mien_testsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mien_testsupport PUBLIC mien::model)
mien_set_warnings(mien_testsupport)

add_executable(mien_model_tests
  AtomicSaveTest.cpp
  BadInputTest.cpp
  ClipTest.cpp
  VocabularyTest.cpp
  LayerRefinementTest.cpp
  VocabularyOverridesTest.cpp
  CurveTest.cpp
  ExpressionFitTest.cpp
  ExpressionTest.cpp
  HeadGeneratorTest.cpp
  HeadParametersTest.cpp
  LidsTest.cpp
  SkinToneTest.cpp
  LimitsTest.cpp
  MuscleKindsFileTest.cpp
  MuscleShapesTest.cpp
  MuscleTest.cpp
  SheetMuscleTest.cpp
  SphincterMuscleTest.cpp
  ObjFileTest.cpp
  PoseEvaluatorTest.cpp
  WrinklesTest.cpp
  WrinkleLinesTest.cpp
  ProjectFileTest.cpp
  RigEditsTest.cpp
  RigTest.cpp
  RigTransferTest.cpp
  ConformTest.cpp
  LidSweepTest.cpp
  TargetPartsTest.cpp
  TrigTest.cpp
  WatersFaceTest.cpp
)
target_link_libraries(mien_model_tests PRIVATE mien::testsupport mien::plugin_waters GTest::gtest_main)
target_compile_definitions(mien_model_tests PRIVATE
  MIEN_RESOURCES="${PROJECT_SOURCE_DIR}/resources"
  MIEN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  # Data other people made, beside the checkout on the development machines only: tests that
  # read it skip (with a message) where it is absent.
  MIEN_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
mien_set_warnings(mien_model_tests)
gtest_discover_tests(mien_model_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS model)

add_executable(mien_cli_tests CliTest.cpp RefineLayerCliTest.cpp AnalyzeLandmarksCliTest.cpp AnalyzeAnimationCliTest.cpp
  AnalyzeWatersSetCliTest.cpp)
target_link_libraries(mien_cli_tests PRIVATE mien::testsupport GTest::gtest_main)
target_compile_definitions(mien_cli_tests PRIVATE MIEN_EXECUTABLE="$<TARGET_FILE:mien>" MIEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MIEN_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
add_dependencies(mien_cli_tests mien)
mien_set_warnings(mien_cli_tests)
gtest_discover_tests(mien_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

# `mien dataset`: it renders, so it runs with the render tests (under an X server).
add_executable(mien_dataset_tests DatasetCliTest.cpp)
target_link_libraries(mien_dataset_tests PRIVATE mien::testsupport GTest::gtest_main)
target_compile_definitions(mien_dataset_tests PRIVATE MIEN_EXECUTABLE="$<TARGET_FILE:mien>")
add_dependencies(mien_dataset_tests mien)
mien_set_warnings(mien_dataset_tests)
gtest_discover_tests(mien_dataset_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)

# The model must stay free of Qt and VTK (docs/ARCHITECTURE.md).
add_test(NAME ModelIsolation
         COMMAND ${CMAKE_COMMAND} -DMODEL_DIR=${PROJECT_SOURCE_DIR}/core/model
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/ModelIsolation.cmake)
set_tests_properties(ModelIsolation PROPERTIES LABELS model)
add_test(NAME LayerCheck
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/LayerCheck.cmake)
set_tests_properties(LayerCheck PROPERTIES LABELS model)

# The benchmark must keep working (and its JSON output parse) even though its figures are only
# read by people: one tiny case, run briefly.
if(MIEN_BUILD_BENCHMARKS)
  add_test(NAME BenchSmoke
           COMMAND mien_bench --benchmark_filter=BM_PoseEvaluate/vertices:1000/muscles:18
                   --benchmark_min_time=0.01 --benchmark_format=json)
  set_tests_properties(BenchSmoke PROPERTIES LABELS bench
                       PASS_REGULAR_EXPRESSION "\"ns_per_vertex_muscle\": [0-9]")
endif()

# Screenshot regression tests: one line each (cmake/MienRenderTest.cmake). They need an X server;
# `scripts/quickstart test` runs the suite under xvfb-run when there is no DISPLAY.
add_executable(mien_compare_images render/CompareImages.cpp)
target_link_libraries(mien_compare_images PRIVATE ${VTK_LIBRARIES})
vtk_module_autoinit(TARGETS mien_compare_images MODULES ${VTK_LIBRARIES})
mien_set_warnings(mien_compare_images)

include(MienRenderTest)
mien_add_render_test(neutral_smooth --display smooth)
mien_add_render_test(neutral_flat --display flat)
mien_add_render_test(neutral_wireframe --display wireframe)
mien_add_render_test(neutral_wireframe_xray --display wireframe-xray --camera three-quarter)
mien_add_render_test(neutral_points --display points)
mien_add_render_test(neutral_comic --display comic --camera three-quarter)
mien_add_render_test(neutral_three_quarter --camera three-quarter)
mien_add_render_test(neutral_left --camera left)
mien_add_render_test(smooth_display --subdivide 1 --expression Happiness --camera three-quarter)
mien_add_render_test(muscles_and_tags --show muscles,tags --camera three-quarter)
# Each muscle kind's glyph, coloured by its contraction: the default face's sphincters in a
# pucker, and a rig with a sphincter and a pair of sheets (tests/data/muscle-kinds.mien).
mien_add_render_test(muscles_sphincters --show muscles --expression Pucker)
mien_add_render_test(muscle_kinds "${PROJECT_SOURCE_DIR}/tests/data/muscle-kinds.mien" --show muscles
                     --camera three-quarter --set Orbicularis_Oris=0.6 --set Left_Frontalis_Sheet=0.8)
mien_add_render_test(normals --show normals --display wireframe)
mien_add_render_test(normals_every --show normals --normals-every 4 --camera three-quarter)
foreach(expression Happiness Sadness Anger Fear Surprise Disgust)
  mien_add_render_test(expression_${expression} --expression ${expression})
endforeach()
mien_add_render_test(blink --expression Blink --camera three-quarter)
mien_add_render_test(jaw_open --expression "Jaw open" --camera three-quarter)
mien_add_render_test(head_turned --set head_y=25 --set head_x=-10 --camera front)
mien_add_render_test(sheet --sheet)
mien_add_render_test(textured_tile "${PROJECT_SOURCE_DIR}/tests/data/textured/tile.obj")
mien_add_render_test(tile_part_hidden "${PROJECT_SOURCE_DIR}/tests/data/textured/tile.obj" --hide-part checker)
mien_add_render_test(example_project "${PROJECT_SOURCE_DIR}/resources/examples/ellipsoid-head.mien" --show muscles,tags)

# A PNG sequence of a clip: one file per frame, FIRST to LAST inclusive, in a fresh folder.
add_test(NAME render.frames
         COMMAND sh -c "rm -rf frames && \"$<TARGET_FILE:mien>\" render \"${PROJECT_SOURCE_DIR}/resources/examples/ellipsoid-head.mien\" --clip Talk --frames 3:8 --size 64x64 -q -o frames && test -f frames/frame_0003.png && test -f frames/frame_0008.png && test ! -e frames/frame_0009.png && test ! -e frames/frame_0002.png && test $(ls frames | wc -l) -eq 6"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(render.frames PROPERTIES LABELS render)

add_executable(mien_render_tests render/PickTest.cpp render/PngWriterTest.cpp render/PoseUploadTest.cpp
  render/SkinLookTest.cpp render/VtkMessagesTest.cpp)
target_link_libraries(mien_render_tests PRIVATE mien::render GTest::gtest_main)
mien_set_warnings(mien_render_tests)
if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
  target_sources(mien_render_tests PRIVATE sanitizers/KeepMesaLoaded.cpp) # see that file
endif()
gtest_discover_tests(mien_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)

# Imported meshes rendered: parts, textures (and the shared data sets, when present).
add_executable(mien_import_render_tests render/ImportedMeshRenderTest.cpp)
target_link_libraries(mien_import_render_tests PRIVATE mien::render mien::plugins_builtin GTest::gtest_main)
target_compile_definitions(mien_import_render_tests PRIVATE
  MIEN_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data" MIEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
mien_set_warnings(mien_import_render_tests)
if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
  target_sources(mien_import_render_tests PRIVATE sanitizers/KeepMesaLoaded.cpp)
endif()
gtest_discover_tests(mien_import_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render)

# Plugins: a real one loaded at run time, and broken ones the loader must refuse.
foreach(kind 1 2 3)
  add_library(mien_broken_plugin_${kind} MODULE plugins/BrokenPlugins.cpp)
  target_compile_definitions(mien_broken_plugin_${kind} PRIVATE MIEN_BROKEN_KIND=${kind})
  target_link_libraries(mien_broken_plugin_${kind} PRIVATE mien::plugin)
  set_target_properties(mien_broken_plugin_${kind} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden)
endforeach()
# The exporters' files are read back through Assimp (found in plugins/, but imported targets are
# visible only below the folder that finds them).
find_package(assimp REQUIRED)
add_executable(mien_plugin_tests ClipImportTest.cpp GltfExportTest.cpp MeshImportTest.cpp PapagayoImportTest.cpp
  PlyExportTest.cpp PluginTest.cpp
  TextureImportTest.cpp ValidFilesOpenTest.cpp)
target_link_libraries(mien_plugin_tests PRIVATE mien::plugins_builtin mien::testsupport assimp::assimp GTest::gtest_main)
target_compile_definitions(mien_plugin_tests PRIVATE
  MIEN_WATERS_MODULE="$<TARGET_FILE:mien_waters_module>"
  MIEN_BROKEN_VERSION="$<TARGET_FILE:mien_broken_plugin_1>"
  MIEN_BROKEN_SYMBOL="$<TARGET_FILE:mien_broken_plugin_2>"
  MIEN_BROKEN_THROWS="$<TARGET_FILE:mien_broken_plugin_3>"
  MIEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(mien_plugin_tests mien_waters_module mien_broken_plugin_1 mien_broken_plugin_2 mien_broken_plugin_3)
mien_set_warnings(mien_plugin_tests)
gtest_discover_tests(mien_plugin_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS plugins)

# A clip as an Ogg Theora video, through VTK's movie writer.
add_test(NAME render.video
         COMMAND sh -c "rm -f clip.ogv && \"$<TARGET_FILE:mien>\" render --clip Talk --frames 0:9 --size 64x64 -q --video clip.ogv && test -s clip.ogv && head -c 4 clip.ogv | grep -q OggS"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(render.video PROPERTIES LABELS render)

# The curve editor's widgets, with synthesised input. They need an X server (xcb), like the
# renders: `scripts/quickstart test` provides Xvfb.
find_package(Qt6 REQUIRED COMPONENTS Widgets Test)
add_executable(mien_gui_curves_tests gui/CurveViewTest.cpp)
target_link_libraries(mien_gui_curves_tests PRIVATE mien::gui_curves Qt6::Test GTest::gtest)
target_compile_definitions(mien_gui_curves_tests PRIVATE
  MIEN_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}")
mien_set_warnings(mien_gui_curves_tests)
# Listing the tests (at build time) creates no QApplication, so the build needs no display.
gtest_discover_tests(mien_gui_curves_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gui)

# The workstation, driven by synthesised input under Xvfb (GuiTestMain.cpp makes the QApplication).
add_executable(mien_gui_tests
  gui/AnalysisPanelTest.cpp
  gui/ClipImportTest.cpp
  gui/GuiTestMain.cpp
  gui/ImportedPartsTest.cpp
  gui/LandmarksToolTest.cpp
  gui/MuscleKindsEditTest.cpp
  gui/RecoveryTest.cpp
  gui/UndoIntegrityTest.cpp
  gui/VocabularyViewsTest.cpp
  gui/ViewportTest.cpp
  gui/WorkstationTest.cpp
)
target_include_directories(mien_gui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/gui)
target_link_libraries(mien_gui_tests PRIVATE mien::gui Qt6::Test GTest::gtest)
target_compile_definitions(mien_gui_tests PRIVATE MIEN_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  MIEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
mien_set_warnings(mien_gui_tests)
if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
  target_sources(mien_gui_tests PRIVATE sanitizers/KeepMesaLoaded.cpp) # see that file
endif()
gtest_discover_tests(mien_gui_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gui)

# `mien --screenshot`: the whole window, first frame and thumbnails drawn, written as a PNG of the
# asked size (checked in the PNG header: width and height are bytes 16..23).
add_test(NAME gui.screenshot
         COMMAND sh -c "rm -f window.png && HOME=\"$PWD/home\" \"$<TARGET_FILE:mien>\" --screenshot window.png --size 1200x800 --expression Happiness --clip Talk --time 0.4 && od -An -tx1 -j16 -N8 window.png | tr -d ' \\n' | grep -qx 000004b000000320"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(gui.screenshot PROPERTIES LABELS gui)
