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

// One vertex through the chain, each step with its formula and numbers (V, then a click: window/vertex_tool.h).
// `armed`: waiting for the click. Returns true when the user asks to pick another vertex.
bool drawVertexPanel(bool armed, const VertexTrace* trace, const std::string& object_label, int frame_width,
                     int frame_height);

// A diamond on the traced vertex, with its index; (x, y) in the draw list's pixels, top-left origin.
void drawVertexMarker(ImDrawList* list, float x, float y, uint32_t index);

// Model, View, Projection and their product as 4x4 tables with the formula each comes from.
void drawMatricesPanel(const MatrixChain& chain, const std::string& object_label);

}  // namespace sp
