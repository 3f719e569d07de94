# mien::model — the face, Waters' muscles, tags, primitives, expressions, clips and the project
# file. Depends on Eigen, nlohmann-json and TBB (threads for the pose evaluation) only: no Qt,
# no VTK (tests/ModelIsolation checks this).
add_library(mien_model STATIC
  AtomicFile.cpp
  Clip.cpp
  Curve.cpp
  Document.cpp
  Expression.cpp
  JsonReader.cpp
  JsonText.cpp
  LinearMuscle.cpp
  ObjFile.cpp
  PoseEvaluator.cpp
  Primitive.cpp
  ProjectFile.cpp
  Rig.cpp
  Tag.cpp
  TriangleMesh.cpp
)
add_library(mien::model ALIAS mien_model)
target_include_directories(mien_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mien_model PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json TBB::tbb)
mien_set_warnings(mien_model)
