find_package(benchmark REQUIRED)
add_executable(mien_bench PoseBench.cpp AnalysisBench.cpp)
target_link_libraries(mien_bench PRIVATE mien::testsupport benchmark::benchmark)
mien_set_warnings(mien_bench)

# The renderer's costs (needs an X server: xvfb-run -a build/bench/mien_render_bench).
add_executable(mien_render_bench RenderBench.cpp)
target_link_libraries(mien_render_bench PRIVATE mien::render benchmark::benchmark)
mien_set_warnings(mien_render_bench)

# The workstation's response to a slider drag (needs an X server: xvfb-run -a build/bench/mien_gui_bench).
add_executable(mien_gui_bench WorkstationBench.cpp)
target_link_libraries(mien_gui_bench PRIVATE mien::gui benchmark::benchmark)
mien_set_warnings(mien_gui_bench)
