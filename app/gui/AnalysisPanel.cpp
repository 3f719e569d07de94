// The Analysis dock (see AnalysisPanel.h).

#include "gui/AnalysisPanel.h"

#include "common/TargetShape.h"
#include "gui/Session.h"
#include "model/pose/PoseEvaluator.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

namespace mien::gui
{

// What the worker thread shares with the panel: its own copy of the face (the document may be
// edited while it runs), the progress it reports and the result it leaves.
struct AnalysisPanel::Job
{
  model::Face face;
  model::FitTarget target;
  model::FitOptions options;
  std::atomic<int> iteration{0};
  std::atomic<bool> cancel{false};
  std::atomic<bool> done{false};
  model::FitResult result;
  std::string error;
};

AnalysisPanel::AnalysisPanel(Session& session, QWidget* parent)
  : QWidget(parent)
  , session_(session)
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  auto* form = new QFormLayout;
  auto* fileRow = new QHBoxLayout;
  targetLabel_ = new QLabel(tr("none"));
  targetLabel_->setObjectName("analysisTarget");
  auto* choose = new QPushButton(tr("File…"));
  choose->setToolTip(tr("A posed copy of this face's mesh (OBJ, PLY, …): the same vertices in the same order"));
  fileRow->addWidget(targetLabel_, 1);
  fileRow->addWidget(choose);
  form->addRow(tr("Target"), fileRow);
  morphs_ = new QComboBox;
  morphs_->setObjectName("analysisMorphs");
  morphs_->setToolTip(tr("Or one of the face's imported morph targets (blend shapes)"));
  form->addRow(tr("Morph target"), morphs_);
  layout->addLayout(form);

  auto* runRow = new QHBoxLayout;
  fitButton_ = new QPushButton(tr("Fit"));
  fitButton_->setToolTip(tr("Find the primitive values with which the rig reproduces the target"));
  cancelButton_ = new QPushButton(tr("Cancel"));
  progress_ = new QProgressBar;
  progress_->setRange(0, model::FitOptions{}.maxIterations);
  progress_->setFormat(tr("iteration %v"));
  runRow->addWidget(fitButton_);
  runRow->addWidget(cancelButton_);
  runRow->addWidget(progress_, 1);
  layout->addLayout(runRow);

  summary_ = new QLabel;
  summary_->setObjectName("analysisSummary");
  summary_->setWordWrap(true);
  summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(summary_);
  values_ = new QTableWidget(0, 2);
  values_->setObjectName("analysisValues");
  values_->setHorizontalHeaderLabels({tr("Primitive"), tr("Value")});
  values_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  values_->verticalHeader()->setVisible(false);
  values_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  layout->addWidget(values_, 1);
  showResidual_ = new QCheckBox(tr("Show the residual on the face"));
  showResidual_->setChecked(true);
  layout->addWidget(showResidual_);
  auto* keepRow = new QHBoxLayout;
  name_ = new QLineEdit;
  name_->setObjectName("analysisName");
  name_->setPlaceholderText(tr("expression name"));
  keep_ = new QPushButton(tr("Keep as expression"));
  apply_ = new QPushButton(tr("Use as pose"));
  keepRow->addWidget(name_, 1);
  keepRow->addWidget(keep_);
  keepRow->addWidget(apply_);
  layout->addLayout(keepRow);

  poller_ = new QTimer(this);
  poller_->setInterval(30);
  connect(poller_, &QTimer::timeout, this, &AnalysisPanel::poll);
  connect(choose, &QPushButton::clicked, this, &AnalysisPanel::chooseFile);
  connect(morphs_, &QComboBox::activated, this, [this](int index) {
    if (index > 0)
    {
      setTargetMorph(morphs_->itemText(index));
    }
  });
  connect(fitButton_, &QPushButton::clicked, this, &AnalysisPanel::fit);
  connect(cancelButton_, &QPushButton::clicked, this, &AnalysisPanel::cancel);
  connect(showResidual_, &QCheckBox::toggled, this, &AnalysisPanel::showResidual);
  connect(keep_, &QPushButton::clicked, this, [this] { keepAsExpression(name_->text()); });
  connect(apply_, &QPushButton::clicked, this, &AnalysisPanel::applyToPose);
  // The values are the face's as it was fitted: a new face or rig makes them stale.
  connect(&session_, &Session::documentReplaced, this, [this] {
    target_.reset();
    targetLabel_->setText(tr("none"));
    refreshMorphs();
    clearResult();
  });
  connect(&session_, &Session::rigChanged, this, &AnalysisPanel::clearResult);
  refreshMorphs();
  clearResult();
}

AnalysisPanel::~AnalysisPanel()
{
  if (job_)
  {
    job_->cancel = true;
  }
  if (worker_.joinable())
  {
    worker_.join();
  }
}

void AnalysisPanel::refreshMorphs()
{
  morphs_->clear();
  morphs_->addItem(tr("(none)"));
  for (const model::MorphTarget& morph : session_.face().morphTargets)
  {
    morphs_->addItem(QString::fromStdString(morph.name));
  }
  morphs_->setEnabled(morphs_->count() > 1);
}

void AnalysisPanel::chooseFile()
{
  const QString path = QFileDialog::getOpenFileName(this, tr("Analysis target"), {},
                                                    tr("Meshes (*.obj *.ply *.off *.stl);;All files (*)"));
  if (!path.isEmpty())
  {
    setTargetFile(path);
  }
}

bool AnalysisPanel::setTargetFile(const QString& path)
{
  try
  {
    target_ = app::readTargetShape(path.toStdString(), session_.face());
  }
  catch (const std::exception& e)
  {
    emit message(tr("Analysis: %1").arg(QString::fromLocal8Bit(e.what())), true);
    return false;
  }
  targetName_ = QFileInfo(path).completeBaseName();
  targetLabel_->setText(QFileInfo(path).fileName());
  targetLabel_->setToolTip(path);
  morphs_->setCurrentIndex(0);
  name_->setText(targetName_);
  clearResult();
  return true;
}

bool AnalysisPanel::setTargetMorph(const QString& name)
{
  for (const model::MorphTarget& morph : session_.face().morphTargets)
  {
    if (QString::fromStdString(morph.name) == name)
    {
      target_ = session_.face().mesh.restPositions() + morph.deltas;
      targetName_ = name;
      targetLabel_->setText(tr("morph target %1").arg(name));
      targetLabel_->setToolTip({});
      morphs_->setCurrentText(name);
      name_->setText(name);
      clearResult();
      return true;
    }
  }
  emit message(tr("Analysis: the face has no morph target \"%1\"").arg(name), true);
  return false;
}

void AnalysisPanel::fit()
{
  if (fitting() || !target_)
  {
    if (!target_)
    {
      emit message(tr("Analysis: choose a target first"), true);
    }
    return;
  }
  clearResult();
  job_ = std::make_shared<Job>();
  job_->face = session_.face();
  job_->target.positions = *target_;
  std::shared_ptr<Job> job = job_;
  // A plain pointer: the job holds this function, so a shared one would keep the job alive for
  // ever. The worker's own share keeps it alive while the fit runs.
  job->options.progress = [raw = job.get()](int iteration, double) {
    raw->iteration = iteration + 1;
    return !raw->cancel.load();
  };
  worker_ = std::thread([job] {
    try
    {
      job->result = model::fitExpression(job->face, job->target, job->options);
    }
    catch (const std::exception& e)
    {
      job->error = e.what();
    }
    job->done = true;
  });
  fitButton_->setEnabled(false);
  cancelButton_->setEnabled(true);
  progress_->setValue(0);
  summary_->setText(tr("Fitting %1…").arg(targetName_));
  poller_->start();
}

void AnalysisPanel::cancel()
{
  if (job_)
  {
    job_->cancel = true;
  }
}

void AnalysisPanel::poll()
{
  if (!job_)
  {
    poller_->stop();
    return;
  }
  progress_->setValue(job_->iteration.load());
  if (job_->done)
  {
    finish();
  }
}

void AnalysisPanel::finish()
{
  poller_->stop();
  worker_.join();
  const std::shared_ptr<Job> job = std::move(job_);
  fitButton_->setEnabled(true);
  cancelButton_->setEnabled(false);
  if (!job->error.empty())
  {
    summary_->setText({});
    emit message(tr("Analysis: %1").arg(QString::fromStdString(job->error)), true);
  }
  else if (job->result.cancelled)
  {
    summary_->setText(tr("Cancelled after %n iteration(s).", nullptr, job->result.iterations));
  }
  else if (!(job->face.rig == session_.face().rig))
  {
    summary_->setText(tr("The rig changed while fitting: fit again."));
  }
  else
  {
    result_ = job->result;
    showResult();
  }
  emit fitFinished();
}

void AnalysisPanel::showResult()
{
  const model::FitResult& fit = *result_;
  QString text = tr("%1 iterations, %2 poses. Residual rms %3, max %4 (%5% of the head's size); "
                    "explains %6% of the target's displacement.")
                   .arg(fit.iterations)
                   .arg(fit.evaluations)
                   .arg(fit.rms, 0, 'g', 3)
                   .arg(fit.max, 0, 'g', 3)
                   .arg(100.0 * fit.max / fit.size, 0, 'g', 2)
                   .arg(100.0 * fit.explained, 0, 'f', 1);
  if (!fit.regions.empty())
  {
    text += tr(" Worst region: %1 (rms %2).")
              .arg(QString::fromStdString(fit.regions.front().name))
              .arg(fit.regions.front().rms, 0, 'g', 3);
  }
  for (const model::FitConfusion& c : fit.confusable)
  {
    text +=
      tr(" %1 and %2 cannot be told apart.").arg(QString::fromStdString(c.first), QString::fromStdString(c.second));
  }
  summary_->setText(text);
  const model::PrimitiveSet primitives(session_.face().rig);
  values_->setRowCount(0);
  for (int i = 0; i < primitives.size(); ++i)
  {
    const float value = fit.values[static_cast<size_t>(i)];
    if (std::fabs(value - primitives[i].defaultValue) > 1e-4f)
    {
      const int row = values_->rowCount();
      values_->insertRow(row);
      values_->setItem(row, 0, new QTableWidgetItem(QString::fromStdString(primitives[i].name)));
      values_->setItem(row, 1, new QTableWidgetItem(QString::number(value, 'f', 3)));
    }
  }
  keep_->setEnabled(true);
  apply_->setEnabled(true);
  showResidual();
}

void AnalysisPanel::showResidual()
{
  if (!result_ || !showResidual_->isChecked() || !target_)
  {
    emit residualChanged({}, 0.0f);
    return;
  }
  // The distance from the fitted pose to the target at each vertex, red where it is largest.
  model::PosedFace posed;
  model::PoseEvaluator(session_.face()).evaluate(result_->values, posed);
  std::vector<float> distances(static_cast<size_t>(posed.positions.cols()));
  for (Eigen::Index v = 0; v < posed.positions.cols(); ++v)
  {
    distances[static_cast<size_t>(v)] = (posed.positions.col(v) - target_->col(v)).norm();
  }
  // The scale's top: the worst residual, but at least a thousandth of the head (so a fit that is
  // right everywhere shows white, not its float rounding in red).
  emit residualChanged(distances, std::max(result_->max, 1e-3f * result_->size));
}

void AnalysisPanel::clearResult()
{
  if (result_)
  {
    result_.reset();
    emit residualChanged({}, 0.0f);
  }
  values_->setRowCount(0);
  summary_->setText(target_ ? tr("Ready to fit %1.").arg(targetName_) : tr("Choose a target to fit."));
  fitButton_->setEnabled(target_.has_value() && !fitting());
  cancelButton_->setEnabled(fitting());
  keep_->setEnabled(false);
  apply_->setEnabled(false);
}

void AnalysisPanel::keepAsExpression(const QString& name)
{
  const QString trimmed = name.trimmed();
  if (!result_ || trimmed.isEmpty())
  {
    emit message(tr("Analysis: %1").arg(result_ ? tr("the expression needs a name") : tr("fit first")), true);
    return;
  }
  model::ExpressionLibrary library = session_.document().library;
  model::Expression expression =
    model::fromValues(trimmed.toStdString(), result_->values, model::PrimitiveSet(session_.face().rig));
  expression.description = "analysed from " + targetName_.toStdString();
  try
  {
    library.find(expression.name) ? library.replace(expression.name, std::move(expression))
                                  : library.add(std::move(expression));
  }
  catch (const std::exception& e)
  {
    emit message(tr("Analysis: %1").arg(e.what()), true);
    return;
  }
  session_.setLibrary(std::move(library), tr("Keep analysed expression %1").arg(trimmed));
}

void AnalysisPanel::applyToPose()
{
  if (result_)
  {
    session_.setPoseValues(result_->values, tr("Use analysed pose %1").arg(targetName_));
  }
}

} // namespace mien::gui
