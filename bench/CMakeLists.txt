find_package(benchmark REQUIRED)
add_executable(mien_bench PoseBench.cpp AnalysisBench.cpp TransferBench.cpp)
target_link_libraries(mien_bench PRIVATE mien::testsupport benchmark::benchmark)
# The ICT-FaceKit run reads ../shared/data when it is beside the checkout (skipped otherwise).
target_compile_definitions(mien_bench PRIVATE MIEN_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
mien_set_warnings(mien_bench)

# The renderer's costs (needs an X server: xvfb-run -a build/bench/mien_render_bench).
add_executable(mien_render_bench RenderBench.cpp)
target_link_libraries(mien_render_bench PRIVATE mien::render benchmark::benchmark)
mien_set_warnings(mien_render_bench)

# The workstation's response to a slider drag (needs an X server: xvfb-run -a build/bench/mien_gui_bench).
add_executable(mien_gui_bench WorkstationBench.cpp)
target_link_libraries(mien_gui_bench PRIVATE mien::gui benchmark::benchmark)
mien_set_warnings(mien_gui_bench)
