# The application layer: the `mien` program. For now its command-line subcommands; the Qt
# workstation joins it later (it will become `mien` with no subcommand).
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
# Sanitizer builds (preset "asan"): keep Mesa loaded so its leaks can be suppressed by name.
if(CMAKE_CXX_FLAGS MATCHES "sanitize=address")
  target_sources(mien PRIVATE ${PROJECT_SOURCE_DIR}/tests/sanitizers/KeepMesaLoaded.cpp)
endif()
install(TARGETS mien RUNTIME DESTINATION bin)
