#pragma once
// The built-in clip importers and exporters: takes from performance capture (Live Link Face CSV, OpenFace 2.x
// FeatureExtraction CSV, py-feat CSV) and lip sync (Rhubarb Lip Sync's TSV, JSON and XML, Moho/Papagayo switch
// files, Papagayo's .pgo documents), each read completely and checked before anything is returned. docs/vocabularies.md describes the formats and how
// each maps onto the face.

#include "plugin/Plugin.h"

#include <memory>

namespace mien::plugin
{

std::unique_ptr<ClipImporter> makeLiveLinkImporter();
std::unique_ptr<ClipImporter> makeOpenFaceImporter();
std::unique_ptr<ClipImporter> makePyFeatImporter();
std::unique_ptr<ClipImporter> makeRhubarbTsvImporter();
std::unique_ptr<ClipImporter> makeRhubarbJsonImporter();
std::unique_ptr<ClipImporter> makeRhubarbXmlImporter();
std::unique_ptr<ClipImporter> makeMohoSwitchImporter();
std::unique_ptr<ClipImporter> makePapagayoImporter();
// A clip out as a Live Link Face CSV (ARKit's shapes read back from each frame's pose).
std::unique_ptr<ClipExporter> makeLiveLinkExporter();
// A clip out as an action-unit CSV in OpenFace's columns (FACS units read back from each frame).
std::unique_ptr<ClipExporter> makeAuCsvExporter();

} // namespace mien::plugin
