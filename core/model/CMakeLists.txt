# mien::model — the face, Waters' muscles, tags, primitives, expressions, clips and the project
# file. Depends on Eigen, nlohmann-json and TBB (threads for the pose evaluation) only: no Qt,
# no VTK (tests/ModelIsolation checks this).
#
# Folders, bottom first; a file includes only from its own folder or those before it
# (tests/LayerCheck.cmake checks this, docs/ARCHITECTURE.md says why each file is where it is):
#   base → mesh → rig → animation → vocabulary → pose → analysis → transfer → document → formats → generator
add_library(mien_model STATIC
  base/AtomicFile.cpp
  base/JsonReader.cpp
  base/JsonText.cpp
  base/TemporaryFile.cpp
  base/TextScanner.cpp
  base/Version.cpp
  mesh/FaceImage.cpp
  mesh/Landmarks.cpp
  mesh/MeshGraph.cpp
  mesh/MeshChecks.cpp
  mesh/SurfaceLocator.cpp
  mesh/TriangleMesh.cpp
  rig/Face.cpp
  rig/Muscle.cpp
  rig/MuscleShapes.cpp
  rig/SheetMuscle.cpp
  rig/SphincterMuscle.cpp
  rig/Primitive.cpp
  rig/Rig.cpp
  rig/Tag.cpp
  animation/Clip.cpp
  animation/Curve.cpp
  animation/DatasetSampler.cpp
  animation/Expression.cpp
  animation/MorphAnimation.cpp
  animation/RandomExpression.cpp
  analysis/ExpressionFit.cpp
  analysis/RigidDerivatives.cpp
  analysis/SequenceClip.cpp
  vocabulary/LayerRefinement.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/vocabulary/DefaultVocabularies.cpp
  vocabulary/Take.cpp
  vocabulary/Vocabulary.cpp
  vocabulary/VocabularyOverrides.cpp
  pose/BlockOrder.cpp
  pose/BlockPass.cpp
  pose/MorphTargets.cpp
  pose/MuscleLanes.cpp
  pose/NormalBatch.cpp
  pose/PoseBlocks.cpp
  pose/PoseEvaluator.cpp
  pose/Wrinkles.cpp
  pose/RigidTransforms.cpp
  pose/Simd.cpp
  transfer/Conform.cpp
  transfer/LandmarkGuess.cpp
  transfer/LidSweep.cpp
  transfer/MouthInterior.cpp
  transfer/MouthSides.cpp
  transfer/RigTransfer.cpp
  transfer/SpaceWarp.cpp
  transfer/TagTransfer.cpp
  transfer/TargetParts.cpp
  document/Document.cpp
  document/IntersectionCheck.cpp
  document/RigEdits.cpp
  formats/ObjFile.cpp
  formats/ProjectFile.cpp
  formats/ProjectReader.cpp
  formats/ProjectWriter.cpp
  generator/Brows.cpp
  generator/DefaultFace.cpp
  generator/Ears.cpp
  generator/Hair.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generator/DefaultLibrary.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generator/KnownTopologies.cpp
  generator/EyeCut.cpp
  generator/Lids.cpp
  generator/HeadGenerator.cpp
  generator/HeadGrid.cpp
  generator/HeadLandmarks.cpp
  generator/HeadParameters.cpp
  generator/HeadRig.cpp
  generator/WrinkleLines.cpp
  generator/HeadShape.cpp
  generator/MouthParts.cpp
  generator/MouthSeam.cpp
  generator/SkinTone.cpp
)
add_library(mien::model ALIAS mien_model)
set_source_files_properties(base/Version.cpp PROPERTIES COMPILE_DEFINITIONS "MIEN_VERSION=\"${PROJECT_VERSION}\"")

# The default face's expression library, embedded so that the program needs no file on disk.
set(library_json "${PROJECT_SOURCE_DIR}/resources/library/default-expressions.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${library_json}")
file(READ "${library_json}" MIEN_DEFAULT_LIBRARY_JSON)
configure_file(generator/DefaultLibrary.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generator/DefaultLibrary.cpp @ONLY)
# The vocabulary layers (FACS, ARKit, visemes), embedded the same way.
foreach(layer facs arkit visemes)
  set(layer_json "${PROJECT_SOURCE_DIR}/resources/vocabularies/${layer}.json")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${layer_json}")
  string(TOUPPER "${layer}" upper)
  file(READ "${layer_json}" MIEN_${upper}_JSON)
endforeach()
configure_file(vocabulary/DefaultVocabularies.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/vocabulary/DefaultVocabularies.cpp @ONLY)
# The known topologies' landmark files (docs/landmarks.md), embedded the same way.
foreach(topology mediapipe-canonical ict-facekit)
  set(landmarks_json "${PROJECT_SOURCE_DIR}/resources/landmarks/${topology}.json")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${landmarks_json}")
  string(REGEX REPLACE "-.*" "" short "${topology}")
  string(TOUPPER "${short}" upper)
  file(READ "${landmarks_json}" MIEN_LANDMARKS_${upper}_JSON)
endforeach()
configure_file(generator/KnownTopologies.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generator/KnownTopologies.cpp @ONLY)
# Includes name their layer and folder: #include "model/rig/Rig.h".
target_include_directories(mien_model PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(mien_model PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json TBB::tbb)
mien_set_warnings(mien_model)
# The pose evaluator's fast path must give the reference loop's bits: no fused multiply-add
# contraction anywhere in the model (GCC contracts a * b + c whenever the target has FMA, as under
# -march=native), so that the scalar kernels, their SSE and AVX2 lanes and the plain loop agree.
target_compile_options(mien_model PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
