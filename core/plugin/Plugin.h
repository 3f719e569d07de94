#pragma once
// The plugin interfaces: importers bring faces and rigs in, exporters take documents out, clip
// importers bring takes (performance capture, lip sync) in as clips, clip exporters take a clip
// out as a take other tools read. No Qt, no VTK. A plugin is a shared library exporting two C symbols:
//   int  mien_plugin_interface_version();               // must return interfaceVersion
//   void mien_plugin_register(mien::plugin::Registry&); // adds its importers and exporters
// Built-in plugins register the same way, linked statically (plugins/builtins).
// (The interface version is checked because the registry's layout is compiled into a plugin.)

#include "model/animation/MorphAnimation.h"
#include "model/document/Document.h"
#include "model/vocabulary/Take.h"
#include "plugin/Options.h"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace mien::plugin
{

// 2: read() and write() take their checked options; exporters say what they write.
// 3: clip importers and exporters.
inline constexpr int interfaceVersion = 3;

enum Provides : unsigned
{
  providesMesh = 1,
  providesTags = 2,
  providesMuscles = 4,
  providesExpressions = 8,
  providesClips = 16,
};

struct ImportResult
{
  model::Document document;
  std::vector<std::string> warnings;
  std::vector<model::MorphAnimation> morphAnimations; // the file's morph-weight animations, if it has any
};

class Importer
{
public:
  virtual ~Importer() = default;
  virtual std::string name() const = 0;
  virtual std::vector<std::string> extensions() const = 0; // with the dot: ".mien"
  virtual unsigned provides() const = 0;
  // 0: cannot read it; otherwise how sure the importer is (best wins), up to 100.
  virtual int score(const std::filesystem::path& path) const = 0;
  // Throws (FileFormatError, std::runtime_error) with a message naming the file.
  // `options` holds a value for every option this importer declares.
  virtual ImportResult read(const std::filesystem::path& path, const Options& options) const = 0;
  virtual std::vector<OptionSpec> options() const { return {}; }
};

class Exporter
{
public:
  virtual ~Exporter() = default;
  virtual std::string name() const = 0;
  virtual std::vector<std::string> extensions() const = 0;
  // What the file carries beyond the posed mesh (Provides flags: expressions, clips, ...).
  virtual unsigned provides() const { return providesMesh; }
  // Writes the document in the given pose, atomically. Throws std::runtime_error naming the file.
  virtual void write(const model::Document& document, const model::PosedFace& posed, const std::filesystem::path& path,
                     const Options& options) const = 0;
  virtual std::vector<OptionSpec> options() const { return {}; }
};

struct TakeResult
{
  model::Take take;
  std::vector<std::string> warnings;
};

// Reads a take: a performance-capture or lip-sync file, frame by frame, in the vocabulary it
// speaks (model/vocabulary/Take.h); `mien import-clip` maps it onto the face's primitives through
// the layers and adds it to a document as a clip. Shaped like Importer: several formats share an
// extension (.csv), so score() looks into the file.
class ClipImporter
{
public:
  virtual ~ClipImporter() = default;
  virtual std::string name() const = 0;
  virtual std::vector<std::string> extensions() const = 0; // with the dot: ".csv"
  // 0: cannot read it; otherwise how sure the importer is (best wins), up to 100.
  virtual int score(const std::filesystem::path& path) const = 0;
  // Throws FileFormatError naming the file, the line and the column (or the JSON pointer) and
  // what was expected; a file that fails gives nothing, never part of a take.
  virtual TakeResult read(const std::filesystem::path& path, const Options& options) const = 0;
  virtual std::vector<OptionSpec> options() const { return {}; }
};

// Writes one clip of a document as a take (`mien export-clip`): the clip sampled frame by frame
// and read back through a vocabulary layer (model/vocabulary/Take.h, clipToTake).
class ClipExporter
{
public:
  virtual ~ClipExporter() = default;
  virtual std::string name() const = 0;
  virtual std::vector<std::string> extensions() const = 0;
  // Atomically; throws std::runtime_error naming the file (which is then unchanged).
  virtual void write(const model::Document& document, const model::Clip& clip, const std::filesystem::path& path,
                     const Options& options) const = 0;
  virtual std::vector<OptionSpec> options() const { return {}; }
};

struct PluginRecord
{
  std::string name;
  std::string version;
  std::string origin; // "built-in" or the library's path
  std::vector<std::string> importers;
  std::vector<std::string> exporters;
  std::vector<std::string> clipImporters;
  std::vector<std::string> clipExporters;
};

class Registry
{
public:
  // Called by a plugin's register function.
  void beginPlugin(std::string name, std::string version);
  void addImporter(std::unique_ptr<Importer> importer);
  void addExporter(std::unique_ptr<Exporter> exporter);
  void addClipImporter(std::unique_ptr<ClipImporter> importer);
  void addClipExporter(std::unique_ptr<ClipExporter> exporter);

  // Loads every shared library in the folders (nonexistent folders are skipped). A library
  // that fails to load, is built for another interface version or throws while registering
  // is reported in problems() and skipped; nothing it added stays.
  void loadFrom(const std::vector<std::filesystem::path>& folders);
  // One library; returns false (and records why) when it is refused.
  bool load(const std::filesystem::path& library);

  // The importer with the best score for the file, or the one named `forced`. Throws
  // std::runtime_error when none can read it.
  const Importer& importerFor(const std::filesystem::path& path, const std::string& forced = {}) const;
  const Exporter& exporterFor(const std::filesystem::path& path, const std::string& forced = {}) const;
  const ClipImporter& clipImporterFor(const std::filesystem::path& path, const std::string& forced = {}) const;
  const ClipExporter& clipExporterFor(const std::filesystem::path& path, const std::string& forced = {}) const;

  const std::vector<PluginRecord>& plugins() const { return plugins_; }
  const std::vector<std::string>& problems() const { return problems_; }
  const std::vector<std::unique_ptr<Importer>>& importers() const { return importers_; }
  const std::vector<std::unique_ptr<Exporter>>& exporters() const { return exporters_; }
  const std::vector<std::unique_ptr<ClipImporter>>& clipImporters() const { return clipImporters_; }
  const std::vector<std::unique_ptr<ClipExporter>>& clipExporters() const { return clipExporters_; }

  ~Registry();

private:
  std::string origin_ = "built-in";
  std::vector<PluginRecord> plugins_;
  std::vector<std::string> problems_;
  std::vector<std::unique_ptr<Importer>> importers_;
  std::vector<std::unique_ptr<Exporter>> exporters_;
  std::vector<std::unique_ptr<ClipImporter>> clipImporters_;
  std::vector<std::unique_ptr<ClipExporter>> clipExporters_;
  std::vector<void*> libraries_; // kept open for as long as their objects live
};

// Checks the user's option text against the plugin's declaration, then reads or writes.
ImportResult readWith(const Importer& importer, const std::filesystem::path& path, const OptionText& options = {});
TakeResult readTakeWith(const ClipImporter& importer, const std::filesystem::path& path,
                        const OptionText& options = {});
void writeWith(const Exporter& exporter, const model::Document& document, const model::PosedFace& posed,
               const std::filesystem::path& path, const OptionText& options = {});

// The folders listed in MIEN_PLUGIN_PATH (':'-separated), then `installFolder` when given.
std::vector<std::filesystem::path> pluginFolders(const std::filesystem::path& installFolder = {});

// Score of a file by its extension: longer matches win (".rig.json" beats ".json"), as in
// 3D Slicer's readers.
int extensionScore(const std::filesystem::path& path, const std::vector<std::string>& extensions);

} // namespace mien::plugin
