#include "gui/ExpressionLibraryPanel.h"

#include "gui/Session.h"
#include "gui/ThumbnailRenderer.h"
#include "gui/ToolBarAction.h"
#include "model/base/AtomicFile.h"
#include "model/base/FileFormatError.h"
#include "model/base/Limits.h"
#include "model/formats/ProjectFile.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QSlider>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>

#include <sstream>

namespace mien::gui
{

namespace
{

std::string contentKey(const model::Expression& e)
{
  std::ostringstream key;
  for (const auto& [name, value] : e.values)
  {
    key << name << '=' << value << ';';
  }
  return key.str();
}

} // namespace

ExpressionLibraryPanel::ExpressionLibraryPanel(Session& session, QWidget* parent)
  : QWidget(parent)
  , session_(session)
  , thumbnails_(std::make_unique<ThumbnailRenderer>(96))
{
  QToolBar* tools = buildWidgets();
  addToolActions(tools);
  connectSignals();
  rebuild();
}

QToolBar* ExpressionLibraryPanel::buildWidgets()
{
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 4, 4, 4);
  search_ = new QLineEdit;
  search_->setPlaceholderText(tr("Filter by name, tag or description"));
  search_->setClearButtonEnabled(true);
  layout->addWidget(search_);
  auto* tools = new QToolBar;
  tools->setToolButtonStyle(Qt::ToolButtonTextOnly);
  tools->setIconSize(QSize(16, 16));
  layout->addWidget(tools);
  list_ = new QListWidget;
  list_->setObjectName("expressionList");
  list_->setIconSize(QSize(64, 64));
  list_->setSelectionMode(QAbstractItemView::ExtendedSelection);
  list_->setUniformItemSizes(true);
  layout->addWidget(list_, 1);
  auto* strength = new QHBoxLayout;
  strength->addWidget(new QLabel(tr("Intensity")));
  intensity_ = new QSlider(Qt::Horizontal);
  intensity_->setRange(0, 200);
  intensity_->setValue(100);
  auto* percent = new QLabel("100%");
  percent->setMinimumWidth(40);
  connect(intensity_, &QSlider::valueChanged, percent, [percent](int v) { percent->setText(QString("%1%").arg(v)); });
  strength->addWidget(intensity_, 1);
  strength->addWidget(percent);
  layout->addLayout(strength);
  return tools;
}

void ExpressionLibraryPanel::addToolActions(QToolBar* tools)
{
  addToolBarAction(tools, this, tr("New"), tr("Add the current pose to the library"), [this] {
    bool ok = false;
    const QString name = QInputDialog::getText(this, tr("New expression"), tr("Name:"), QLineEdit::Normal,
                                               tr("Expression %1").arg(session_.document().library.size() + 1), &ok);
    if (ok)
    {
      newFromCurrent(name);
    }
  });
  addToolBarAction(tools, this, tr("Update"), tr("Replace the selected expression's values by the current pose"),
                   [this] { updateSelected(); });
  addToolBarAction(tools, this, tr("Rename"), tr("Rename the selected expression"), [this] {
    bool ok = false;
    const QString name =
      QInputDialog::getText(this, tr("Rename expression"), tr("New name:"), QLineEdit::Normal, selectedName(), &ok);
    if (ok)
    {
      renameSelected(name);
    }
  });
  addToolBarAction(tools, this, tr("Duplicate"), tr("Copy the selected expression"), [this] { duplicateSelected(); });
  addToolBarAction(tools, this, tr("Delete"), tr("Remove the selected expressions"), [this] { deleteSelected(); });
  addToolBarAction(tools, this, tr("Mirror"), tr("Add the selected expression with left and right swapped"),
                   [this] { mirrorSelected(); });
  addToolBarAction(tools, this, tr("Blend…"), tr("Mix the selected expressions with weights into a new one"),
                   [this] { askBlend(); });
  tools->addSeparator();
  addToolBarAction(tools, this, tr("Import…"), tr("Add the expressions of a library file"), [this] {
    const QString path = QFileDialog::getOpenFileName(this, tr("Import expression library"), {},
                                                      tr("Expression libraries (*.json);;All files (*)"));
    if (!path.isEmpty())
    {
      importLibrary(path);
    }
  });
  addToolBarAction(tools, this, tr("Export…"), tr("Write the library to a file"), [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export expression library"), "library.json",
                                                      tr("Expression libraries (*.json)"));
    if (!path.isEmpty())
    {
      exportLibrary(path);
    }
  });
}

void ExpressionLibraryPanel::connectSignals()
{
  connect(search_, &QLineEdit::textChanged, this, &ExpressionLibraryPanel::filter);
  connect(list_, &QListWidget::itemDoubleClicked, this,
          [this](QListWidgetItem* item) { emit applyRequested(item->text(), intensity()); });
  connect(&session_, &Session::libraryChanged, this, &ExpressionLibraryPanel::rebuild);
  // The same values look different on another rig, but a handle drag changes the rig many times
  // a second: the thumbnails are redrawn once the rig has kept still for a moment (the old ones
  // stay until then), and the list itself is left alone.
  rigSettled_.setSingleShot(true);
  rigSettled_.setInterval(300);
  connect(&rigSettled_, &QTimer::timeout, this, [this] {
    iconCache_.clear();
    refreshThumbnails();
  });
  const auto rigMoved = [this] {
    thumbnailFaceStale_ = true;
    rigSettled_.start();
  };
  connect(&session_, &Session::rigChanged, this, rigMoved);
  connect(&session_, &Session::tagsChanged, this, rigMoved); // a painted jaw tag opens the mouth differently
  connect(&session_, &Session::documentReplaced, this, [this] {
    rigSettled_.stop();
    iconCache_.clear();
    thumbnails_->setFace(nullptr);
    thumbnailFaceStale_ = true;
    rebuild();
  });
}

ExpressionLibraryPanel::~ExpressionLibraryPanel() = default;

float ExpressionLibraryPanel::intensity() const
{
  return static_cast<float>(intensity_->value()) / 100.0f;
}

QString ExpressionLibraryPanel::selectedName() const
{
  const QList<QListWidgetItem*> items = list_->selectedItems();
  if (!items.isEmpty())
  {
    return items.front()->text();
  }
  return list_->currentItem() != nullptr ? list_->currentItem()->text() : QString();
}

void ExpressionLibraryPanel::showEvent(QShowEvent* event)
{
  QWidget::showEvent(event);
  refreshThumbnails(); // thumbnails wait until the list can be seen
}

bool ExpressionLibraryPanel::thumbnailsPending() const
{
  if (rigSettled_.isActive())
  {
    return true;
  }
  for (const model::Expression& e : session_.document().library.expressions())
  {
    if (iconCache_.count(contentKey(e)) == 0)
    {
      return true;
    }
  }
  return false;
}

void ExpressionLibraryPanel::select(const QString& name)
{
  for (int i = 0; i < list_->count(); ++i)
  {
    if (list_->item(i)->text() == name)
    {
      list_->setCurrentItem(list_->item(i));
      return;
    }
  }
}

void ExpressionLibraryPanel::rebuild()
{
  const QString current = selectedName();
  list_->clear();
  for (const model::Expression& e : session_.document().library.expressions())
  {
    auto* item = new QListWidgetItem(QString::fromStdString(e.name), list_);
    QString tip = QString::fromStdString(e.description);
    if (!e.tags.empty())
    {
      QStringList tags;
      for (const auto& t : e.tags)
      {
        tags << QString::fromStdString(t);
      }
      tip += (tip.isEmpty() ? "" : "\n") + tr("Tags: %1").arg(tags.join(", "));
    }
    item->setToolTip(tip);
    const auto cached = iconCache_.find(contentKey(e));
    if (cached != iconCache_.end())
    {
      item->setIcon(cached->second);
    }
  }
  select(current);
  filter(search_->text());
  refreshThumbnails();
}

void ExpressionLibraryPanel::refreshThumbnails()
{
  if (thumbnailsQueued_)
  {
    return;
  }
  thumbnailsQueued_ = true;
  // One thumbnail per turn of the event loop, so the window stays responsive.
  QTimer::singleShot(0, this, [this] {
    thumbnailsQueued_ = false;
    const auto& expressions = session_.document().library.expressions();
    for (int i = 0; i < list_->count() && i < static_cast<int>(expressions.size()); ++i)
    {
      const model::Expression& e = expressions[static_cast<size_t>(i)];
      const std::string key = contentKey(e);
      if (iconCache_.count(key) != 0)
      {
        continue;
      }
      if (!isVisible())
      {
        return; // drawn when shown
      }
      if (thumbnailFaceStale_) // the renderer's scene is built once per face or rig, not per icon
      {
        thumbnails_->setFace(&session_.face());
        thumbnailFaceStale_ = false;
      }
      const QImage image = thumbnails_->render(model::toValues(e, session_.primitives()));
      iconCache_[key] = QIcon(QPixmap::fromImage(image));
      list_->item(i)->setIcon(iconCache_[key]);
      refreshThumbnails();
      return;
    }
  });
}

void ExpressionLibraryPanel::filter(const QString& text)
{
  const auto& expressions = session_.document().library.expressions();
  for (int i = 0; i < list_->count() && i < static_cast<int>(expressions.size()); ++i)
  {
    const model::Expression& e = expressions[static_cast<size_t>(i)];
    bool match = text.isEmpty() || QString::fromStdString(e.name).contains(text, Qt::CaseInsensitive) ||
                 QString::fromStdString(e.description).contains(text, Qt::CaseInsensitive);
    for (const auto& tag : e.tags)
    {
      match = match || QString::fromStdString(tag).contains(text, Qt::CaseInsensitive);
    }
    list_->item(i)->setHidden(!match);
  }
}

void ExpressionLibraryPanel::newFromCurrent(const QString& name)
{
  model::ExpressionLibrary library = session_.document().library;
  try
  {
    library.add(model::fromValues(name.trimmed().toStdString(), session_.poseValues(), session_.primitives()));
  }
  catch (const std::exception& e)
  {
    emit message(tr("New expression: %1").arg(e.what()), true);
    return;
  }
  session_.setLibrary(std::move(library), tr("New expression %1").arg(name));
  select(name.trimmed());
}

void ExpressionLibraryPanel::updateSelected()
{
  const QString name = selectedName();
  const model::Expression* old = session_.document().library.find(name.toStdString());
  if (old == nullptr)
  {
    emit message(tr("Update: select an expression first"), true);
    return;
  }
  model::Expression updated = model::fromValues(old->name, session_.poseValues(), session_.primitives());
  updated.description = old->description;
  updated.tags = old->tags;
  model::ExpressionLibrary library = session_.document().library;
  library.replace(old->name, std::move(updated));
  session_.setLibrary(std::move(library), tr("Update expression %1").arg(name));
}

void ExpressionLibraryPanel::renameSelected(const QString& name)
{
  const QString from = selectedName();
  model::ExpressionLibrary library = session_.document().library;
  try
  {
    library.rename(from.toStdString(), name.trimmed().toStdString());
  }
  catch (const std::exception& e)
  {
    emit message(tr("Rename: %1").arg(e.what()), true);
    return;
  }
  session_.setLibrary(std::move(library), tr("Rename expression %1 to %2").arg(from, name.trimmed()));
  select(name.trimmed());
}

void ExpressionLibraryPanel::duplicateSelected()
{
  const QString from = selectedName();
  model::ExpressionLibrary library = session_.document().library;
  try
  {
    const std::string copy = library.duplicate(from.toStdString());
    session_.setLibrary(std::move(library), tr("Duplicate expression %1").arg(from));
    select(QString::fromStdString(copy));
  }
  catch (const std::exception& e)
  {
    emit message(tr("Duplicate: %1").arg(e.what()), true);
  }
}

void ExpressionLibraryPanel::deleteSelected()
{
  QStringList names;
  for (const QListWidgetItem* item : list_->selectedItems())
  {
    names << item->text();
  }
  if (names.isEmpty() && list_->currentItem() != nullptr)
  {
    names << list_->currentItem()->text();
  }
  if (names.isEmpty())
  {
    return;
  }
  model::ExpressionLibrary library = session_.document().library;
  for (const QString& name : names)
  {
    library.remove(name.toStdString());
  }
  session_.setLibrary(std::move(library), names.size() == 1 ? tr("Delete expression %1").arg(names.front())
                                                            : tr("Delete %1 expressions").arg(names.size()));
}

void ExpressionLibraryPanel::mirrorSelected()
{
  const QString from = selectedName();
  const model::Expression* e = session_.document().library.find(from.toStdString());
  if (e == nullptr)
  {
    emit message(tr("Mirror: select an expression first"), true);
    return;
  }
  model::ExpressionLibrary library = session_.document().library;
  std::string name = e->name + " mirrored";
  for (int n = 2; library.find(name) != nullptr; ++n)
  {
    name = e->name + " mirrored " + std::to_string(n);
  }
  library.add(model::mirrored(*e, session_.primitives(), name));
  session_.setLibrary(std::move(library), tr("Mirror expression %1").arg(from));
  select(QString::fromStdString(name));
}

void ExpressionLibraryPanel::blendSelected(const std::map<std::string, float>& weights, const QString& name)
{
  std::vector<std::pair<const model::Expression*, float>> parts;
  for (const auto& [part, weight] : weights)
  {
    if (const model::Expression* e = session_.document().library.find(part))
    {
      parts.emplace_back(e, weight);
    }
  }
  if (parts.empty())
  {
    emit message(tr("Blend: select the expressions to mix"), true);
    return;
  }
  model::ExpressionLibrary library = session_.document().library;
  try
  {
    library.add(model::blend(name.trimmed().toStdString(), parts));
  }
  catch (const std::exception& e)
  {
    emit message(tr("Blend: %1").arg(e.what()), true);
    return;
  }
  session_.setLibrary(std::move(library), tr("Blend into %1").arg(name.trimmed()));
  select(name.trimmed());
}

void ExpressionLibraryPanel::askBlend()
{
  QList<QListWidgetItem*> items = list_->selectedItems();
  if (items.size() < 2)
  {
    emit message(tr("Blend: select two or more expressions (Ctrl+click)"), true);
    return;
  }
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Blend expressions"));
  auto* form = new QFormLayout(&dialog);
  auto* name = new QLineEdit(tr("Blend"));
  form->addRow(tr("Name"), name);
  std::vector<std::pair<QString, QDoubleSpinBox*>> fields;
  for (const QListWidgetItem* item : items)
  {
    auto* weight = new QDoubleSpinBox;
    weight->setRange(-2, 2);
    weight->setSingleStep(0.1);
    weight->setValue(1.0 / items.size());
    form->addRow(item->text(), weight);
    fields.emplace_back(item->text(), weight);
  }
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  form->addRow(buttons);
  connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  if (dialog.exec() != QDialog::Accepted)
  {
    return;
  }
  std::map<std::string, float> weights;
  for (const auto& [part, field] : fields)
  {
    weights[part.toStdString()] = static_cast<float>(field->value());
  }
  blendSelected(weights, name->text());
}

bool ExpressionLibraryPanel::importLibrary(const QString& path)
{
  try
  {
    const std::string text = model::readInputFile(path.toStdString(), model::limits::maxFileBytes);
    std::vector<std::string> warnings;
    const model::ExpressionLibrary incoming =
      model::parseLibrary(text, path.toStdString(), session_.primitives(), warnings);
    model::ExpressionLibrary library = session_.document().library;
    int added = 0;
    for (const model::Expression& e : incoming.expressions())
    {
      model::Expression copy = e;
      for (int n = 2; library.find(copy.name) != nullptr; ++n)
      {
        copy.name = e.name + " (" + std::to_string(n) + ")";
      }
      library.add(std::move(copy));
      ++added;
    }
    for (const auto& w : warnings)
    {
      emit message(QString::fromStdString(w), true);
    }
    session_.setLibrary(std::move(library), tr("Import %1 expressions").arg(added));
    emit message(tr("Imported %1 expressions from %2").arg(added).arg(path), false);
    return true;
  }
  catch (const std::exception& e)
  {
    emit message(QString::fromStdString(e.what()), true);
    return false;
  }
}

bool ExpressionLibraryPanel::exportLibrary(const QString& path)
{
  try
  {
    model::writeFileAtomically(path.toStdString(), model::libraryToText(session_.document().library));
    emit message(tr("Wrote the library to %1").arg(path), false);
    return true;
  }
  catch (const std::exception& e)
  {
    emit message(QString::fromStdString(e.what()), true);
    return false;
  }
}

} // namespace mien::gui
