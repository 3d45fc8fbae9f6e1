// The pixel inspector's panel (I, then a click on the view, pins a probe),
// the marker on the pinned pixel, and the Matrices panel of the transformation
// chain. They show what inspect/fragment_inspector.h computed; no GL.
#pragma once

#include <optional>
#include <string>

#include "inspect/fragment_inspector.h"

struct ImDrawList;

namespace sp {

struct InspectorView {
    bool armed = false;                 // the next click on the view pins a probe
    std::optional<Inspection> result;   // of the pinned pixel
    int frame_width = 0, frame_height = 0;
};
struct InspectorAction {
    bool arm = false;    // "Pick a pixel" pressed
    bool unpin = false;  // "Unpin" pressed
};
InspectorAction drawInspectorPanel(const InspectorView& view);

// A crosshair on the probed pixel; (x, y) in the draw list's pixels, top-left origin.
void drawProbeMarker(ImDrawList* list, float x, float y);

// Model, View, Projection and their product as 4x4 tables with the formula each comes from.
void drawMatricesPanel(const MatrixChain& chain, const std::string& object_label);

}  // namespace sp
