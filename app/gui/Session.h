#pragma once
// The open document as the workstation edits it: the Document, the current pose, the file it
// came from, and the one undo stack every edit goes through.
//
// Every edit is a DocumentEdit: the new value of one or more whole parts of the document (rig,
// tags, library, clips, pose). The command keeps the parts' values from before, so undo and redo
// restore them exactly, whatever the edit was; and edits with the same nonzero merge id (one
// slider sweep, one handle drag) merge into one undo step. The model knows nothing of undo.

#include "Document.h"
#include "Expression.h"
#include "Primitive.h"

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
  std::optional<Rig> rig;
  std::optional<TagSet> tags;
  std::optional<ExpressionLibrary> library;
  std::optional<std::vector<Clip>> clips;
  std::optional<Expression> pose; // the current primitive values, by name

  unsigned mask() const;

  // One part each (designated initialisers would warn about the parts left out).
  static DocumentParts ofRig(Rig value) { DocumentParts p; p.rig = std::move(value); return p; }
  static DocumentParts ofTags(TagSet value) { DocumentParts p; p.tags = std::move(value); return p; }
  static DocumentParts ofLibrary(ExpressionLibrary value) { DocumentParts p; p.library = std::move(value); return p; }
  static DocumentParts ofClips(std::vector<Clip> value) { DocumentParts p; p.clips = std::move(value); return p; }
  static DocumentParts ofPose(Expression value) { DocumentParts p; p.pose = std::move(value); return p; }
};

class Session : public QObject
{
  Q_OBJECT

public:
  explicit Session(QObject* parent = nullptr);
  ~Session() override;

  const Document& document() const { return document_; }
  const Face& face() const { return document_.face; }
  PrimitiveSet primitives() const { return document_.primitives(); }
  QUndoStack* undoStack() { return &undo_; }

  // The pose being edited in adjust mode (primitive name -> value; absent = default).
  const Expression& pose() const { return pose_; }
  PrimitiveValues poseValues() const;
  // The pose with these primitives set; a value equal to the primitive's default is dropped,
  // so a pose names only what differs from rest.
  Expression poseWith(const std::vector<std::pair<std::string, float>>& values) const;

  const std::filesystem::path& filePath() const { return path_; }
  bool isModified() const { return !undo_.isClean(); }

  // A new document (open, new): the undo history starts afresh.
  void replaceDocument(Document document, std::filesystem::path path);
  // Writes the project atomically and marks the document saved. Throws on failure (nothing
  // changes then).
  void saveAs(const std::filesystem::path& path);

  // Marks the document as changed since it was saved (a recovered document).
  void markModified() { undo_.resetClean(); }

  // One undoable edit. `mergeId` != 0 merges with the previous edit of the same id and parts.
  void edit(const QString& action, DocumentParts after, int mergeId = 0);

  // Conveniences over edit().
  void setPrimitive(const std::string& name, float value, int mergeId = 0);
  void setPoseValues(const PrimitiveValues& values, const QString& action, int mergeId = 0);
  void setMuscle(int index, const LinearMuscle& muscle, const QString& action, int mergeId = 0);
  void setRig(Rig rig, const QString& action, int mergeId = 0);
  void setTags(TagSet tags, const QString& action, int mergeId = 0);
  void setLibrary(ExpressionLibrary library, const QString& action);
  void setClip(int index, Clip clip, const QString& action, int mergeId = 0);
  void setClips(std::vector<Clip> clips, const QString& action);

  // A fresh merge id for one gesture (a drag, a slider sweep).
  static int newMergeId();

  // Applies parts without undo: for the undo commands only.
  void apply(const DocumentParts& parts);
  DocumentParts capture(unsigned mask) const;

signals:
  void documentReplaced(); // a new face: views rebuild
  void rigChanged();
  void tagsChanged();
  void libraryChanged();
  void clipsChanged();
  void poseChanged();
  void fileChanged(); // path or saved state

private:
  Document document_;
  Expression pose_;
  std::filesystem::path path_;
  QUndoStack undo_;
};

} // namespace mien::gui
