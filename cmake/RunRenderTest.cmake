# Runs one screenshot test; see MienRenderTest.cmake.
string(REPLACE "|" ";" arguments "${ARGS}")
file(MAKE_DIRECTORY "${OUT_DIR}")
set(actual "${OUT_DIR}/${NAME}.png")
set(difference "${OUT_DIR}/${NAME}.diff.png")
file(REMOVE "${actual}" "${difference}")
execute_process(COMMAND "${MIEN}" render ${arguments} --size 400x400 -o "${actual}"
                RESULT_VARIABLE result ERROR_VARIABLE errors)
# Under the sanitizer preset, LeakSanitizer's own exit-time tracer can crash beside Mesa's threads
# ("Tracer caught signal 11": a failure of the tool, not a finding; docs/reliability.md). Then the
# render runs once more with the leak check off: AddressSanitizer still checks every access.
if(NOT result EQUAL 0 AND errors MATCHES "Tracer caught signal")
  message(STATUS "LeakSanitizer's tracer crashed (not a finding); rendering again without the leak check")
  set(ENV{ASAN_OPTIONS} "$ENV{ASAN_OPTIONS}:detect_leaks=0")
  file(REMOVE "${actual}")
  execute_process(COMMAND "${MIEN}" render ${arguments} --size 400x400 -o "${actual}"
                  RESULT_VARIABLE result ERROR_VARIABLE errors)
endif()
if(NOT result EQUAL 0)
  message(FATAL_ERROR "mien render failed (${result}):\n${errors}")
endif()
if(DEFINED ENV{MIEN_UPDATE_BASELINES} AND "$ENV{MIEN_UPDATE_BASELINES}")
  file(COPY_FILE "${actual}" "${BASELINE}")
  message(STATUS "baseline refreshed: ${BASELINE}")
  return()
endif()
if(NOT EXISTS "${BASELINE}")
  message(FATAL_ERROR "no baseline ${BASELINE}\n  the actual image is ${actual}\n"
                      "  look at it, then run with MIEN_UPDATE_BASELINES=1 to adopt it")
endif()
execute_process(COMMAND "${COMPARE}" "${BASELINE}" "${actual}" "${THRESHOLD}" "${difference}"
                RESULT_VARIABLE result OUTPUT_VARIABLE report ERROR_VARIABLE errors)
message(STATUS "${report}")
if(NOT result EQUAL 0)
  message(FATAL_ERROR "image differs from ${BASELINE}: ${report}${errors}\n  actual: ${actual}\n"
                      "  difference: ${difference}")
endif()
