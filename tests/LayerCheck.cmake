# Fails when an #include points up a layer. The layers, bottom first:
#   core/model (its folders in order: base mesh rig animation vocabulary pose analysis transfer document formats generator)
#   → core/render, core/plugin → plugins → app
# A model file may include its own folder and the folders before it, never one after; the model
# includes nothing of render, plugin, plugins or app; render and plugin include nothing of
# plugins or app. Run with -DSOURCE_DIR=<repository>.
set(model_order base mesh rig animation vocabulary pose analysis transfer document formats generator)
set(offenders "")
set(count 0)

# The paths a file includes in quotes ("model/rig/Rig.h"), in order.
function(quoted_includes source out)
  file(STRINGS "${source}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
  set(includes "")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([^\"]+)\".*" "\\1" include "${line}")
    list(APPEND includes "${include}")
  endforeach()
  set(${out} "${includes}" PARENT_SCOPE)
endfunction()

function(rank_of_include include out)
  set(rank -1)
  if(include MATCHES "^model/([a-z]+)/")
    list(FIND model_order "${CMAKE_MATCH_1}" rank)
  endif()
  set(${out} ${rank} PARENT_SCOPE)
endfunction()

file(GLOB_RECURSE model_files "${SOURCE_DIR}/core/model/*.h" "${SOURCE_DIR}/core/model/*.cpp"
     "${SOURCE_DIR}/core/model/*.in")
foreach(source IN LISTS model_files)
  file(RELATIVE_PATH rel "${SOURCE_DIR}/core/model" "${source}")
  string(REGEX MATCH "^[a-z]+" folder "${rel}")
  list(FIND model_order "${folder}" own)
  if(own LESS 0)
    list(APPEND offenders "${rel}: not in a model folder (${model_order})")
    continue()
  endif()
  quoted_includes("${source}" includes)
  foreach(include IN LISTS includes)
    math(EXPR count "${count} + 1")
    if(NOT include MATCHES "^model/")
      list(APPEND offenders "core/model/${rel}: includes \"${include}\" (the model includes only model/...)")
      continue()
    endif()
    rank_of_include("${include}" rank)
    if(rank LESS 0 OR rank GREATER own)
      list(APPEND offenders "core/model/${rel}: includes \"${include}\", above ${folder}/")
    endif()
  endforeach()
endforeach()

# render and plugin: the model and themselves only.
file(GLOB_RECURSE core_files "${SOURCE_DIR}/core/render/*.h" "${SOURCE_DIR}/core/render/*.cpp"
     "${SOURCE_DIR}/core/plugin/*.h" "${SOURCE_DIR}/core/plugin/*.cpp")
foreach(source IN LISTS core_files)
  file(RELATIVE_PATH rel "${SOURCE_DIR}" "${source}")
  quoted_includes("${source}" includes)
  foreach(include IN LISTS includes)
    math(EXPR count "${count} + 1")
    if(NOT include MATCHES "^(model|render|plugin)/")
      list(APPEND offenders "${rel}: includes \"${include}\" (core includes only model/, render/, plugin/)")
    endif()
  endforeach()
endforeach()

# plugins: never the application.
file(GLOB_RECURSE plugin_files "${SOURCE_DIR}/plugins/*.h" "${SOURCE_DIR}/plugins/*.cpp")
foreach(source IN LISTS plugin_files)
  file(RELATIVE_PATH rel "${SOURCE_DIR}" "${source}")
  file(STRINGS "${source}" lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"(gui|cli|common)/")
  foreach(line IN LISTS lines)
    list(APPEND offenders "${rel}: ${line} (a plugin never includes the application)")
  endforeach()
endforeach()

if(offenders)
  string(REPLACE ";" "\n  " text "${offenders}")
  message(FATAL_ERROR "includes that point the wrong way:\n  ${text}")
endif()
message(STATUS "checked ${count} includes: every one points down a layer")
