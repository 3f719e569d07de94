# mien::gui — the Qt6 workstation: main window, VTK viewport (a native child window, see
# ViewportWidget.h), the docks, modes and the one undo stack. Depends on the model, the
# renderer and the plugins; nothing below depends on it.
add_library(mien_gui STATIC
  AnalysisPanel.cpp
  LandmarksPanel.cpp
  AnimationPanel.cpp
  CoordinateFields.cpp
  DisplayPanel.cpp
  PluginOptionsDialog.cpp
  ExpressionComposer.cpp
  ExpressionLibraryPanel.cpp
  FaceViewport.cpp
  HeadDialog.cpp
  LogPanel.cpp
  MainWindow.cpp
  MainWindowFiles.cpp
  Modes.cpp
  MuscleEditor.cpp
  MuscleListPanel.cpp
  MusclePropertyPage.cpp
  PivotPanel.cpp
  Playback.cpp
  Session.cpp
  TagPanel.cpp
  UnitSliders.cpp
  UnitWeightsEditor.cpp
  ThumbnailRenderer.cpp
  ViewportWidget.cpp
  Workstation.cpp
)
add_library(mien::gui ALIAS mien_gui)
set_target_properties(mien_gui PROPERTIES AUTOMOC ON)
target_include_directories(mien_gui PUBLIC ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(mien_gui PUBLIC mien::gui_curves mien_app_common mien::render Qt6::Widgets Qt6::OpenGL
                      CLI11::CLI11)
mien_set_warnings(mien_gui)
