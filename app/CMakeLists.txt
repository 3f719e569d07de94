# The application layer: the `mien` program. With a subcommand (info, export, render, plugins)
# it is the command line; without one it opens the Qt workstation.
find_package(Qt6 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets)

# What the command line and the workstation share: opening documents through the plugins.
add_library(mien_app_common STATIC common/ClipImport.cpp common/DocumentLoader.cpp common/TargetShape.cpp)
target_include_directories(mien_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mien_app_common PUBLIC mien::model mien::plugins_builtin)
mien_set_warnings(mien_app_common)

add_library(mien_cli STATIC
  cli/AnalyzeCommand.cpp
  cli/RefineLayer.cpp
  cli/RigCommand.cpp
  cli/ConformCommand.cpp
  cli/DatasetCommand.cpp
  cli/ExportClipCommand.cpp
  cli/ExportCommand.cpp
  cli/ImageSize.cpp
  cli/ImportCheckCommand.cpp
  cli/ImportClipCommand.cpp
  cli/InfoCommand.cpp
  cli/InputOptions.cpp
  cli/PluginsCommand.cpp
  cli/PoseOptions.cpp
  cli/RenderCommand.cpp
)
target_include_directories(mien_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mien_cli PUBLIC mien_app_common mien::render CLI11::CLI11)
mien_set_warnings(mien_cli)

# The workstation: its curve editor widgets (Qt Widgets + the model, no VTK), then the rest.
add_subdirectory(gui/curves)
add_subdirectory(gui)

add_executable(mien main.cpp)
target_link_libraries(mien PRIVATE mien_cli mien::gui)
mien_set_warnings(mien)
# Sanitizer builds (preset "asan"): keep Mesa loaded so its leaks can be suppressed by name.
if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
  target_sources(mien PRIVATE ${PROJECT_SOURCE_DIR}/tests/sanitizers/KeepMesaLoaded.cpp)
endif()
install(TARGETS mien RUNTIME DESTINATION bin)
