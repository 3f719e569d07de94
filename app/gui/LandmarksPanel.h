#pragma once
// The Landmarks dock: the 37 named landmarks (model/mesh/Landmarks.h) placed on the open face, for
// rigging a mesh whose topology Mien does not know (File ▸ Rig imported mesh…). It lists them and
// which are placed; in Place mode it asks for them one by one (the current one's name, what it
// marks and a small front-view diagram of where it goes), a click on the face puts it on the skin
// vertex under the mouse and moves on to the next one not placed; Symmetric also places the
// mirror landmark at the mirrored point. Clear, Clear all, Save… and Load… of the landmarks file.
// Every change to the face's landmarks is one undo step of the session.

#include <Eigen/Core>

#include <QWidget>

#include <string>
#include <vector>

class QCheckBox;
class QLabel;
class QListWidget;
class QPushButton;

namespace mien::gui
{

class Session;
class LandmarkDiagram;

class LandmarksPanel : public QWidget
{
  Q_OBJECT

public:
  explicit LandmarksPanel(Session& session, QWidget* parent = nullptr);

  // The landmark a click places (a defined name).
  const std::string& current() const { return current_; }
  void setCurrent(const std::string& name);
  // Place mode: the viewport's clicks place landmarks (placingChanged asks for its tool).
  void setPlacing(bool placing);
  bool placing() const;
  void setSymmetric(bool symmetric);
  bool symmetric() const;

  // The current landmark on this skin vertex (and its mirror, when Symmetric), one undo step;
  // then the next landmark not placed becomes current.
  void placeAt(int vertex);
  void clearCurrent();
  void clearAll();
  // Every landmark guessed (model::guessLandmarks from the default face), as one undo step.
  void guessAll();
  // The landmarks file; false, with the file's message shown (and nothing changed), on failure.
  bool saveFile(const QString& path);
  bool loadFile(const QString& path);
  // What the panel says under the list (the last error, or what was done).
  QString statusText() const;
  QListWidget* list() const { return list_; }

signals:
  void message(const QString& text, bool warning);
  void placingChanged(bool placing);
  // The placed landmarks' rest positions and which of them is the current one (-1: none), to draw.
  void pointsChanged(const std::vector<Eigen::Vector3f>& points, int highlighted);

private:
  void refresh();
  void showCurrent();
  void showStatus(const QString& text, bool error);
  void advance();

  Session& session_;
  std::string current_;
  QLabel* name_ = nullptr;
  QLabel* description_ = nullptr;
  LandmarkDiagram* diagram_ = nullptr;
  QPushButton* place_ = nullptr;
  QCheckBox* symmetric_ = nullptr;
  QListWidget* list_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* count_ = nullptr;
};

} // namespace mien::gui
