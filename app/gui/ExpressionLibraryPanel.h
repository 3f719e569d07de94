#pragma once
// The expression library: a searchable list with thumbnails, and the library's operations
// (new from the current pose, update, rename, duplicate, delete, mirror, blend, import and
// export a library file). Every change is one undoable edit through the session; applying an
// expression (double-click) is left to the main window, which knows the mode.

#include <QTimer>
#include <QWidget>

#include <map>
#include <memory>
#include <string>

class QLineEdit;
class QListWidget;
class QListWidgetItem;
class QSlider;
class QToolBar;

namespace mien::gui
{

class Session;
class ThumbnailRenderer;

class ExpressionLibraryPanel : public QWidget
{
  Q_OBJECT

public:
  ExpressionLibraryPanel(Session& session, QWidget* parent = nullptr);
  ~ExpressionLibraryPanel() override;

  // Intensity applied expressions are scaled by (0..2, 1 by default).
  float intensity() const;
  QListWidget* list() const { return list_; }
  QString selectedName() const;
  void select(const QString& name);
  // True while thumbnails of the library are still to be drawn.
  bool thumbnailsPending() const;

  // The operations, also used by menus and tests. They report problems through `message`.
  void newFromCurrent(const QString& name);
  void updateSelected();
  void renameSelected(const QString& name);
  void duplicateSelected();
  void deleteSelected();
  void mirrorSelected();
  void blendSelected(const std::map<std::string, float>& weights, const QString& name);
  bool importLibrary(const QString& path);
  bool exportLibrary(const QString& path);

signals:
  void applyRequested(const QString& name, float intensity);
  void message(const QString& text, bool warning);

protected:
  void showEvent(QShowEvent* event) override;

private:
  // The constructor's steps, in order.
  QToolBar* buildWidgets(); // returns the (empty) tool bar
  void addToolActions(QToolBar* tools);
  void connectSignals();

  void rebuild();
  void refreshThumbnails();
  void filter(const QString& text);
  void askBlend();

  Session& session_;
  QLineEdit* search_ = nullptr;
  QListWidget* list_ = nullptr;
  QSlider* intensity_ = nullptr;
  std::unique_ptr<ThumbnailRenderer> thumbnails_;
  std::map<std::string, QIcon> iconCache_; // by expression content (name excluded)
  bool thumbnailsQueued_ = false;
  bool thumbnailFaceStale_ = true; // the thumbnail renderer's scene is of an older face or rig
  QTimer rigSettled_;
};

} // namespace mien::gui
