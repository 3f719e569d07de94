# mien_add_render_test(NAME [mien render arguments...])
# One line per screenshot test (as F3D does): renders the default face (or the FILE given in
# the arguments) at 400x400 with multisampling off, compares it with tests/baselines/NAME.png and,
# on failure or a missing baseline, leaves the actual and difference images in
# <build>/tests/render/ and says where. MIEN_UPDATE_BASELINES=1 in the environment turns a run
# into a refresh of the baselines (look at them before committing).
set(MIEN_RENDER_THRESHOLD 0.05 CACHE STRING "vtkImageDifference thresholded error allowed")

function(mien_add_render_test name)
  set(arguments ${ARGN})
  string(REPLACE ";" "|" joined "${arguments}")
  add_test(NAME render.${name}
           COMMAND ${CMAKE_COMMAND}
                   -DMIEN=$<TARGET_FILE:mien>
                   -DCOMPARE=$<TARGET_FILE:mien_compare_images>
                   -DBASELINE=${PROJECT_SOURCE_DIR}/tests/baselines/${name}.png
                   -DOUT_DIR=${CMAKE_BINARY_DIR}/tests/render
                   -DNAME=${name}
                   -DTHRESHOLD=${MIEN_RENDER_THRESHOLD}
                   -DARGS=${joined}
                   -P ${PROJECT_SOURCE_DIR}/cmake/RunRenderTest.cmake)
  set_tests_properties(render.${name} PROPERTIES LABELS render)
endfunction()
