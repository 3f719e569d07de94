# mien::gui_curves — the keyframe curve editor (graph view, timeline, transport, the panel that
# combines them). Qt Widgets and the model only: no VTK and no undo stack. The widgets never
# change a clip themselves; they emit the edited clip and the application records it and calls
# setClip back, so undo/redo and every other view stay in one place.
add_library(mien_gui_curves STATIC
  ClipEdits.cpp
  ClipEdits.h
  CurveColours.cpp
  CurveColours.h
  CurveEditorPanel.cpp
  CurveEditorPanel.h
  CurveView.cpp
  CurveView.h
  CurveViewDrag.cpp
  CurveViewHitTest.cpp
  CurveViewPaint.cpp
  CurveViewTransform.cpp
  CurveViewTransform.h
  GridTicks.cpp
  GridTicks.h
  TimelineWidget.cpp
  TimelineWidget.h
  TransportBar.cpp
  TransportBar.h
)
add_library(mien::gui_curves ALIAS mien_gui_curves)
set_target_properties(mien_gui_curves PROPERTIES AUTOMOC ON)
target_include_directories(mien_gui_curves PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(mien_gui_curves PUBLIC Qt6::Widgets mien::model)
mien_set_warnings(mien_gui_curves)
