# The application layer: the `mien` program. For now its command-line subcommands; the Qt
# workstation joins it later (it will become `mien` with no subcommand).
find_package(Qt6 REQUIRED COMPONENTS Widgets)

# The workstation's widget libraries (Qt Widgets + the model, no VTK).
add_subdirectory(gui/curves)

add_executable(mien
  cli/main.cpp
  cli/DocumentLoader.cpp
  cli/ExportCommand.cpp
  cli/InfoCommand.cpp
  cli/PluginsCommand.cpp
  cli/PoseOptions.cpp
  cli/RenderCommand.cpp
)
target_link_libraries(mien PRIVATE mien::model mien::render mien::plugins_builtin CLI11::CLI11)
mien_set_warnings(mien)
install(TARGETS mien RUNTIME DESTINATION bin)
