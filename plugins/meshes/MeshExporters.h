#pragma once
// Built-in exporters for mesh files: the posed face (and eyeballs) as PLY.

#include "plugin/Plugin.h"

namespace mien::plugin
{

std::unique_ptr<Exporter> makePlyExporter();

} // namespace mien::plugin
