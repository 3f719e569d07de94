#pragma once
// The muscle editor's tag page: which tag the brush paints (typing a new name makes a new tag
// when painted), the brush's radius and strength, smoothing and clearing a tag, and the strokes
// the viewport's brush sends. The jaw's and eyelids' tags and the muscle hold (where the muscles'
// pull is resisted: the mouth's inside, a rigid part) are always offered.

#include <QWidget>

#include <vector>

class QComboBox;
class QDoubleSpinBox;

namespace mien::gui
{

class Session;

class TagPanel : public QWidget
{
  Q_OBJECT

public:
  explicit TagPanel(Session& session, QWidget* parent = nullptr);

  QString activeTag() const;
  // The tags of the face (and the known ones) into the list, keeping the active one.
  void refreshTagList();
  void brushStroke(const std::vector<int>& vertices, const std::vector<float>& strength, bool erase, int mergeId);

signals:
  void brushChanged(double radius, double strength);
  void message(const QString& text, bool warning);

private:
  void smoothActiveTag();
  void clearActiveTag();

  Session& session_;
  QComboBox* tag_ = nullptr;
  QDoubleSpinBox* radius_ = nullptr;
  QDoubleSpinBox* strength_ = nullptr;
};

} // namespace mien::gui
