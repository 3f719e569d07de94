#pragma once
// The Analysis dock: expression analysis in the workstation (model/analysis/ExpressionFit.h). The
// user chooses a target — a posed copy of the face's mesh from a file, or one of the face's
// imported morph targets — fits it (on a worker thread, with progress and Cancel), reads the
// residuals, sees the residual drawn as colour on the face, and keeps the values as a library
// expression or puts them on the face as the pose (each one undo step).

#include "model/analysis/ExpressionFit.h"

#include <QWidget>

#include <atomic>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QTimer;

namespace mien::gui
{

class Session;

class AnalysisPanel : public QWidget
{
  Q_OBJECT

public:
  explicit AnalysisPanel(Session& session, QWidget* parent = nullptr);
  ~AnalysisPanel() override; // stops and joins a running fit

  // The target: a mesh file (checked against the face: false, with a message, when it does not
  // fit) or a morph target of the face by name.
  bool setTargetFile(const QString& path);
  bool setTargetMorph(const QString& name);
  bool hasTarget() const { return target_.has_value(); }

  void fit(); // starts the fit on a worker thread and returns
  void cancel();
  bool fitting() const { return worker_.joinable(); }
  // The last finished fit, for the face as it was then; null before one, or after the rig changed.
  const model::FitResult* result() const { return result_ ? &*result_ : nullptr; }

  // Each one undo step; they need a finished fit.
  void keepAsExpression(const QString& name);
  void applyToPose();

signals:
  void message(const QString& text, bool warning);
  // The residual per skin vertex to draw on the face (empty: draw none), and its colour scale's top.
  void residualChanged(const std::vector<float>& values, float maximum);
  void fitFinished();

private:
  struct Job;
  void chooseFile();
  void refreshMorphs();
  void poll();
  void finish();
  void showResult();
  void showResidual();
  void clearResult();

  Session& session_;
  std::optional<Eigen::Matrix3Xf> target_;
  QString targetName_;
  std::optional<model::FitResult> result_;
  std::shared_ptr<Job> job_;
  std::thread worker_;
  QTimer* poller_ = nullptr;
  QLabel* targetLabel_ = nullptr;
  QComboBox* morphs_ = nullptr;
  QPushButton* fitButton_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* summary_ = nullptr;
  QTableWidget* values_ = nullptr;
  QCheckBox* showResidual_ = nullptr;
  QLineEdit* name_ = nullptr;
  QPushButton* keep_ = nullptr;
  QPushButton* apply_ = nullptr;
};

} // namespace mien::gui
