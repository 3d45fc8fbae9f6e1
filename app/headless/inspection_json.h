// --probe's output: the pixel inspector's data of each probed pixel, a JSON
// array of one object per probe (docs/inspector.md lists the fields).
#pragma once

#include <string>
#include <vector>

#include "inspect/fragment_inspector.h"

namespace sp {

std::string inspectionsJson(const std::vector<Inspection>& probes);

}  // namespace sp
