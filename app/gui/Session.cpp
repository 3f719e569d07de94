#include "gui/Session.h"

#include "model/document/RigEdits.h"
#include "model/formats/ProjectFile.h"
#include "model/vocabulary/DefaultVocabularies.h"

#include <QUndoCommand>

#include <atomic>
#include <stdexcept>

namespace mien::gui
{

namespace
{

enum PartBit : unsigned
{
  RigBit = 1,
  TagsBit = 2,
  LibraryBit = 4,
  ClipsBit = 8,
  PoseBit = 16,
  LandmarksBit = 32,
  VocabulariesBit = 64,
};

// Replaces whole parts of the document; keeps the values from before for undo.
class DocumentEdit : public QUndoCommand
{
public:
  DocumentEdit(Session& session, const QString& text, DocumentParts after, int mergeId)
    : QUndoCommand(text)
    , session_(session)
    , before_(session.capture(after.mask()))
    , after_(std::move(after))
    , mergeId_(mergeId)
  {
  }

  void undo() override { session_.apply(before_); }
  void redo() override { session_.apply(after_); }
  int id() const override { return mergeId_ == 0 ? -1 : 1; }

  bool mergeWith(const QUndoCommand* other) override
  {
    const auto* next = dynamic_cast<const DocumentEdit*>(other);
    if (next == nullptr || next->mergeId_ != mergeId_ || next->after_.mask() != after_.mask())
    {
      return false;
    }
    after_ = next->after_;
    return true;
  }

private:
  Session& session_;
  DocumentParts before_;
  DocumentParts after_;
  int mergeId_;
};

// Swaps the whole document (a rigged mesh for the mesh-only one); undo swaps it back.
class DocumentSwap : public QUndoCommand
{
public:
  DocumentSwap(Session& session, const QString& text, model::Document other)
    : QUndoCommand(text)
    , session_(session)
    , other_(std::move(other))
  {
  }

  void undo() override { session_.exchangeDocument(other_); }
  void redo() override { session_.exchangeDocument(other_); }

private:
  Session& session_;
  model::Document other_;
};

} // namespace

unsigned DocumentParts::mask() const
{
  return (rig ? RigBit : 0u) | (tags ? TagsBit : 0u) | (library ? LibraryBit : 0u) | (clips ? ClipsBit : 0u) |
         (pose ? PoseBit : 0u) | (landmarks ? LandmarksBit : 0u) | (vocabularies ? VocabulariesBit : 0u);
}

Session::Session(QObject* parent)
  : QObject(parent)
{
  connect(&undo_, &QUndoStack::cleanChanged, this, &Session::fileChanged);
}

Session::~Session()
{
  // The commands refer to this session: drop them before its members go.
  undo_.clear();
}

model::PrimitiveValues Session::poseValues() const
{
  return model::toValues(document_.pose, primitives());
}

void Session::replaceDocument(model::Document document, std::filesystem::path path)
{
  undo_.clear();
  document_ = std::move(document);
  primitives_ = document_.buildPrimitives();
  rebuildVocabularies();
  path_ = std::move(path);
  undo_.setClean();
  emit documentReplaced();
  emit fileChanged();
}

void Session::swapDocument(model::Document document, const QString& action)
{
  undo_.push(new DocumentSwap(*this, action, std::move(document)));
}

void Session::exchangeDocument(model::Document& document)
{
  std::swap(document_, document);
  primitives_ = document_.buildPrimitives();
  rebuildVocabularies();
  emit documentReplaced();
  emit landmarksChanged();
  emit edited();
}

void Session::saveAs(const std::filesystem::path& path)
{
  model::saveProject(document_, path);
  path_ = path;
  undo_.setClean();
  emit fileChanged();
}

void Session::edit(const QString& action, DocumentParts after, int mergeId)
{
  if (after.mask() == 0)
  {
    return;
  }
  undo_.push(new DocumentEdit(*this, action, std::move(after), mergeId));
}

DocumentParts Session::capture(unsigned mask) const
{
  DocumentParts parts;
  if (mask & RigBit)
  {
    parts.rig = document_.face.rig;
  }
  if (mask & TagsBit)
  {
    parts.tags = document_.face.tags;
  }
  if (mask & LibraryBit)
  {
    parts.library = document_.library;
  }
  if (mask & ClipsBit)
  {
    parts.clips = document_.clips;
  }
  if (mask & PoseBit)
  {
    parts.pose = document_.pose;
  }
  if (mask & LandmarksBit)
  {
    parts.landmarks = document_.face.landmarks;
  }
  if (mask & VocabulariesBit)
  {
    parts.vocabularies = document_.vocabularies;
  }
  return parts;
}

void Session::apply(const DocumentParts& parts)
{
  bool structural = false;
  if (parts.rig)
  {
    document_.face.rig = *parts.rig;
    model::PrimitiveSet primitives(document_.face.rig);
    structural = !(primitives == primitives_);
    if (structural)
    {
      primitives_ = std::move(primitives);
    }
  }
  if (parts.tags)
  {
    document_.face.tags = *parts.tags;
  }
  if (parts.library)
  {
    document_.library = *parts.library;
  }
  if (parts.clips)
  {
    document_.clips = *parts.clips;
  }
  if (parts.pose)
  {
    document_.pose = *parts.pose;
  }
  if (parts.landmarks)
  {
    document_.face.landmarks = *parts.landmarks;
  }
  if (parts.vocabularies)
  {
    document_.vocabularies = *parts.vocabularies;
  }
  if (structural || parts.vocabularies)
  {
    rebuildVocabularies(); // before any signal: the composer rebuilds its unit sliders from them
  }
  // Signals after all parts are in, so listeners see a consistent document.
  if (structural)
  {
    emit primitivesChanged();
  }
  if (parts.rig)
  {
    emit rigChanged();
  }
  if (parts.tags)
  {
    emit tagsChanged();
  }
  if (parts.library)
  {
    emit libraryChanged();
  }
  if (parts.clips)
  {
    emit clipsChanged();
  }
  if (parts.landmarks)
  {
    emit landmarksChanged();
  }
  if (structural || parts.vocabularies)
  {
    emit vocabulariesChanged();
  }
  if (parts.pose || parts.rig || parts.tags)
  {
    emit poseChanged(); // the posed face depends on all three
  }
  emit edited();
}

model::Expression Session::poseWith(const std::vector<std::pair<std::string, float>>& values) const
{
  model::Expression pose = document_.pose;
  const model::PrimitiveSet& set = primitives();
  for (const auto& [name, value] : values)
  {
    const auto index = set.find(name);
    if (index && value == set[*index].defaultValue)
    {
      pose.values.erase(name);
    }
    else
    {
      pose.values[name] = value;
    }
  }
  return pose;
}

void Session::setPrimitive(const std::string& name, float value, int mergeId)
{
  edit(QString("Set %1").arg(QString::fromStdString(name)), DocumentParts::ofPose(poseWith({{name, value}})), mergeId);
}

void Session::setPoseValues(const model::PrimitiveValues& values, const QString& action, int mergeId)
{
  model::Expression pose = model::fromValues({}, values, primitives());
  edit(action, DocumentParts::ofPose(std::move(pose)), mergeId);
}

void Session::setMuscle(int index, const model::Muscle& muscle, const QString& action, int mergeId)
{
  model::Rig rig = document_.face.rig;
  if (index < 0 || index >= static_cast<int>(rig.muscles.size()))
  {
    throw std::out_of_range("no muscle " + std::to_string(index));
  }
  model::renameMuscle(rig, index, muscle.name); // a new name: its partner's link and wrinkles follow
  rig.muscles[static_cast<size_t>(index)] = muscle;
  edit(action, DocumentParts::ofRig(std::move(rig)), mergeId);
}

void Session::setRig(model::Rig rig, const QString& action, int mergeId)
{
  edit(action, DocumentParts::ofRig(std::move(rig)), mergeId);
}

void Session::setTags(model::TagSet tags, const QString& action, int mergeId)
{
  edit(action, DocumentParts::ofTags(std::move(tags)), mergeId);
}

void Session::setLibrary(model::ExpressionLibrary library, const QString& action)
{
  edit(action, DocumentParts::ofLibrary(std::move(library)));
}

void Session::setClip(int index, model::Clip clip, const QString& action, int mergeId)
{
  std::vector<model::Clip> clips = document_.clips;
  if (index < 0 || index >= static_cast<int>(clips.size()))
  {
    throw std::out_of_range("no clip " + std::to_string(index));
  }
  clips[static_cast<size_t>(index)] = std::move(clip);
  edit(action, DocumentParts::ofClips(std::move(clips)), mergeId);
}

void Session::setClips(std::vector<model::Clip> clips, const QString& action)
{
  edit(action, DocumentParts::ofClips(std::move(clips)));
}

void Session::setUnitWeights(const std::string& layer, const std::string& unit, const model::NamedWeights& weights,
                             const QString& action)
{
  model::VocabularyOverrides overrides = document_.vocabularies.with(layer, unit, weights);
  if (!(overrides == document_.vocabularies))
  {
    edit(action, DocumentParts::ofVocabularies(std::move(overrides)));
  }
}

void Session::resetUnitWeights(const std::string& layer, const std::string& unit)
{
  if (document_.vocabularies.find(layer, unit) != nullptr)
  {
    edit(tr("Built-in weights of %1").arg(QString::fromStdString(unit)),
         DocumentParts::ofVocabularies(document_.vocabularies.without(layer, unit)));
  }
}

void Session::rebuildVocabularies()
{
  // A face other than the default lacks some of the primitives the layers name: they are left
  // out (the units using them move less). The project's overrides were checked when it was read.
  std::vector<std::string> missing;
  try
  {
    layers_ = model::projectVocabularies(primitives_, document_.vocabularies, &missing);
  }
  catch (const std::exception&)
  {
    layers_ = {};
  }
}

} // namespace mien::gui
