cmake_minimum_required(VERSION 3.25)
# C as well as CXX: VTK's exported targets need MPI::MPI_C (see docs/PLATFORM notes in README).
project(Mien VERSION 0.1.0 DESCRIPTION "Facial expression authoring with simulated muscles"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Plugins are shared modules that link the model: everything is position-independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MIEN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MIEN_BUILD_BENCHMARKS "Build mien_bench (Google Benchmark)" ON)
option(MIEN_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang; preset \"fuzz\")" OFF)
option(MIEN_BUILD_PYTHON "Build the Python module (`import mien`, pybind11) and its tests" ON)

# ccache when the machine has it: a second build of the same sources (another clone, the
# sanitizer preset after a clean) then costs seconds. Paths are made relative to the source tree
# (CCACHE_BASEDIR), so clones in different folders share the cache.
option(MIEN_USE_CCACHE "Compile through ccache when it is installed" ON)
find_program(MIEN_CCACHE ccache)
if(MIEN_USE_CCACHE AND MIEN_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_NOHASHDIR=1 ${MIEN_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_NOHASHDIR=1 ${MIEN_CCACHE})
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(MienWarnings)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(TBB REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
# Debian ships tinygltf compiled; its target is TinyGLTF::TinyGLTF (not the README's TinyGLTF).
find_package(TinyGLTF REQUIRED)
# Always a list of components: a bare find_package(VTK) looks for Debian's Qt5 module.
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel RenderingCore RenderingOpenGL2 RenderingUI FiltersSources
  FiltersCore FiltersGeneral FiltersHybrid FiltersModeling InteractionStyle IOImage IOOggTheora ImagingCore RenderingFreeType
  RenderingAnnotation)

if(MIEN_BUILD_FUZZERS)
  # Everything the fuzz targets link is instrumented for coverage and checked by ASan and UBSan
  # (a UBSan report stops the run like a crash); the targets add -fsanitize=fuzzer (fuzz/).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(app)

if(MIEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MIEN_BUILD_PYTHON)
  add_subdirectory(python) # after enable_testing(): it adds the module's tests
endif()
if(MIEN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(MIEN_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
