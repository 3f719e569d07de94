# Libraries below the application. The model comes first; the renderer (core/render, VTK) will sit
# beside it and depend on it, never the other way round.
add_subdirectory(model)
