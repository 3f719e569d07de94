#pragma once
// The open document as the workstation edits it: the Document, the current pose, the file it
// came from, and the one undo stack every edit goes through.
//
// Every edit is a DocumentEdit: the new value of one or more whole parts of the document (rig,
// tags, library, clips, pose). The command keeps the parts' values from before, so undo and redo
// restore them exactly, whatever the edit was; and edits with the same nonzero merge id (one
// slider sweep, one handle drag) merge into one undo step. The model knows nothing of undo.

#include "model/animation/Expression.h"
#include "model/document/Document.h"
#include "model/rig/Primitive.h"
#include "model/vocabulary/Vocabulary.h"
#include "model/vocabulary/VocabularyOverrides.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <filesystem>
#include <optional>
#include <utility>
#include <vector>

namespace mien::gui
{

// Parts of a document an edit replaces; absent parts are left alone.
struct DocumentParts
{
  std::optional<model::Rig> rig;
  std::optional<model::TagSet> tags;
  std::optional<model::ExpressionLibrary> library;
  std::optional<std::vector<model::Clip>> clips;
  std::optional<model::Expression> pose;                  // the current primitive values, by name
  std::optional<model::Landmarks> landmarks;              // the face's (the Landmarks tool)
  std::optional<model::VocabularyOverrides> vocabularies; // the project's own layer weights

  unsigned mask() const;

  // One part each (designated initialisers would warn about the parts left out).
  static DocumentParts ofRig(model::Rig value)
  {
    DocumentParts p;
    p.rig = std::move(value);
    return p;
  }
  static DocumentParts ofTags(model::TagSet value)
  {
    DocumentParts p;
    p.tags = std::move(value);
    return p;
  }
  static DocumentParts ofLibrary(model::ExpressionLibrary value)
  {
    DocumentParts p;
    p.library = std::move(value);
    return p;
  }
  static DocumentParts ofClips(std::vector<model::Clip> value)
  {
    DocumentParts p;
    p.clips = std::move(value);
    return p;
  }
  static DocumentParts ofPose(model::Expression value)
  {
    DocumentParts p;
    p.pose = std::move(value);
    return p;
  }
  static DocumentParts ofLandmarks(model::Landmarks value)
  {
    DocumentParts p;
    p.landmarks = std::move(value);
    return p;
  }
  static DocumentParts ofVocabularies(model::VocabularyOverrides value)
  {
    DocumentParts p;
    p.vocabularies = std::move(value);
    return p;
  }
};

class Session : public QObject
{
  Q_OBJECT

public:
  explicit Session(QObject* parent = nullptr);
  ~Session() override;

  const model::Document& document() const { return document_; }
  const model::Face& face() const { return document_.face; }
  // The rig's primitives, kept: rebuilt only when the rig's set of primitives changes.
  const model::PrimitiveSet& primitives() const { return primitives_; }
  QUndoStack* undoStack() { return &undo_; }
  // The vocabulary layers (FACS, ARKit, visemes) for the rig's primitives with the project's own
  // weights in place (model::projectVocabularies): rebuilt when either changes.
  const model::Vocabularies& vocabularies() const { return layers_; }

  // The pose being edited in adjust mode (primitive name -> value; absent = default): the
  // document's working pose, saved with it.
  const model::Expression& pose() const { return document_.pose; }
  model::PrimitiveValues poseValues() const;
  // The pose with these primitives set; a value equal to the primitive's default is dropped,
  // so a pose names only what differs from rest.
  model::Expression poseWith(const std::vector<std::pair<std::string, float>>& values) const;

  const std::filesystem::path& filePath() const { return path_; }
  bool isModified() const { return !undo_.isClean(); }

  // A new document (open, new): the undo history starts afresh.
  void replaceDocument(model::Document document, std::filesystem::path path);
  // A new document as one undoable edit (File ▸ Rig imported mesh…): undo brings the document
  // from before back, whole; the file path stays. Views rebuild as for replaceDocument.
  void swapDocument(model::Document document, const QString& action);
  // Writes the project atomically and marks the document saved. Throws on failure (nothing
  // changes then).
  void saveAs(const std::filesystem::path& path);

  // Marks the document as changed since it was saved (a recovered document).
  void markModified() { undo_.resetClean(); }

  // One undoable edit. `mergeId` != 0 (from newMergeId(), gui/MergeId.h) merges with the
  // previous edit of the same id and parts.
  void edit(const QString& action, DocumentParts after, int mergeId = 0);

  // Conveniences over edit().
  void setPrimitive(const std::string& name, float value, int mergeId = 0);
  void setPoseValues(const model::PrimitiveValues& values, const QString& action, int mergeId = 0);
  void setMuscle(int index, const model::Muscle& muscle, const QString& action, int mergeId = 0);
  void setRig(model::Rig rig, const QString& action, int mergeId = 0);
  void setTags(model::TagSet tags, const QString& action, int mergeId = 0);
  void setLibrary(model::ExpressionLibrary library, const QString& action);
  void setClip(int index, model::Clip clip, const QString& action, int mergeId = 0);
  void setClips(std::vector<model::Clip> clips, const QString& action);
  // The project's own weights for one unit of a layer (an override of the built-in layer).
  void setUnitWeights(const std::string& layer, const std::string& unit, const model::NamedWeights& weights,
                      const QString& action);
  // Drops the project's weights for the unit: the built-in layer's again.
  void resetUnitWeights(const std::string& layer, const std::string& unit);

  // Applies parts without undo: for the undo commands only.
  void apply(const DocumentParts& parts);
  // Exchanges the document with `document` without undo: for the undo commands only.
  void exchangeDocument(model::Document& document);
  DocumentParts capture(unsigned mask) const;

signals:
  // After an edit or an undo step, in this order; each says what changed, so that a view does
  // only the work that change needs (a handle drag must not rebuild the composer's sliders).
  void documentReplaced();  // a new face: views rebuild
  void primitivesChanged(); // the set of primitives (a muscle added, removed, renamed, reordered)
  void rigChanged();        // the rig's geometry (and any change of primitivesChanged)
  void tagsChanged();
  void libraryChanged();
  void clipsChanged();
  void poseChanged(); // the current pose, or what it acts on (rig, tags)
  void landmarksChanged();
  void vocabulariesChanged(); // the layers (their weights, or the primitives they are read against)
  void edited();              // last: every part of one edit or undo step is in
  void fileChanged();         // path or saved state

private:
  model::Document document_;
  void rebuildVocabularies();

  model::PrimitiveSet primitives_; // of document_.face.rig
  model::Vocabularies layers_;     // for primitives_ and document_.vocabularies
  std::filesystem::path path_;
  QUndoStack undo_;
};

} // namespace mien::gui
