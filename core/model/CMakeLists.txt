# mien::model — the face, Waters' muscles, tags, primitives, expressions, clips and the project
# file. Depends on Eigen, nlohmann-json and TBB (threads for the pose evaluation) only: no Qt,
# no VTK (tests/ModelIsolation checks this).
add_library(mien_model STATIC
  AtomicFile.cpp
  Clip.cpp
  Curve.cpp
  DefaultFace.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/DefaultLibrary.cpp
  Document.cpp
  Expression.cpp
  Face.cpp
  FaceImage.cpp
  HeadGenerator.cpp
  JsonReader.cpp
  JsonText.cpp
  LinearMuscle.cpp
  MeshChecks.cpp
  MorphTargets.cpp
  ObjFile.cpp
  PoseEvaluator.cpp
  Primitive.cpp
  ProjectFile.cpp
  RandomExpression.cpp
  Rig.cpp
  RigEdits.cpp
  Tag.cpp
  TriangleMesh.cpp
)
add_library(mien::model ALIAS mien_model)

# The default face's expression library, embedded so that the program needs no file on disk.
set(library_json "${PROJECT_SOURCE_DIR}/resources/library/default-expressions.json")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${library_json}")
file(READ "${library_json}" MIEN_DEFAULT_LIBRARY_JSON)
configure_file(DefaultLibrary.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/DefaultLibrary.cpp @ONLY)
target_include_directories(mien_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mien_model PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json TBB::tbb)
mien_set_warnings(mien_model)
