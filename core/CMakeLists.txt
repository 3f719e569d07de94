# Libraries below the application: the model, and the renderer beside it (which depends on the
# model, never the other way round).
add_subdirectory(model)
add_subdirectory(render)
add_subdirectory(plugin)
