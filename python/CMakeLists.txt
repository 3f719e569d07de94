# `import mien` (pybind11, Debian's python3-pybind11): the model, plugins and offscreen renderer
# from Python. Built into build/python/ (PYTHONPATH=build/python), installed into the Python
# site-packages folder of the install prefix with its type stubs (mien.pyi).
# Debian's Python: the packages the module and its tests need (python3-numpy, python3-pytest,
# pybind11-dev) are for it, and a pyenv or venv first on PATH may lack them. Another Python:
# -DPython3_EXECUTABLE=... (with numpy and pytest installed for it).
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module Development.Embed)
find_package(pybind11 CONFIG REQUIRED) # uses the Python3 found above
pybind11_add_module(mien_python NO_EXTRAS MienModule.cpp) # no LTO: the module is glue
set_target_properties(mien_python PROPERTIES OUTPUT_NAME mien LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(mien_python PRIVATE mien_app_common mien::render)
mien_set_warnings(mien_python)
# The stubs beside the module, so editors find them from the build folder too.
configure_file(mien.pyi ${CMAKE_CURRENT_BINARY_DIR}/mien.pyi COPYONLY)
set(MIEN_PYTHON_DIR lib/python3/dist-packages CACHE STRING "Where `import mien` is installed, below the prefix")
install(TARGETS mien_python LIBRARY DESTINATION ${MIEN_PYTHON_DIR})
install(FILES mien.pyi DESTINATION ${MIEN_PYTHON_DIR})

# The module's tests (tests/python, pytest), run by the same test command as the rest.
if(MIEN_BUILD_TESTS)
  add_test(NAME python.module
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python.module PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};MIEN_EXECUTABLE=$<TARGET_FILE:mien>")
endif()

# What a pose costs through Python against the C++ call (docs/python.md): Google Benchmark with
# an embedded interpreter importing the module above.
if(MIEN_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(mien_python_bench PythonBench.cpp)
  target_link_libraries(mien_python_bench PRIVATE mien::model pybind11::embed benchmark::benchmark)
  target_compile_definitions(mien_python_bench PRIVATE MIEN_PYTHON_MODULE_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  add_dependencies(mien_python_bench mien_python)
  mien_set_warnings(mien_python_bench)
endif()
